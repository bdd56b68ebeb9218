# The symbolic proofs of docs/proofs.md (proofs/matrix_proofs.h, Z3), label
# proof: each must return its expected answer; the necessity witnesses are
# confirmed on the exact engine. Measured: 33 s in Release (the safety step
# with 2 and 3 neighbours takes 15-17 s each).
dpmsr_add_test(NAME matrix_proofs_test SOURCES matrix_proofs_test.cc LABEL proof
               LIBS dpmsr::proofs TIMEOUT 300)
