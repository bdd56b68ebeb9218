# The engine contract (model/engine.h): hand-computed steps typed over the
# exact, fast and naive engines.
dpmsr_add_test(NAME engine_test SOURCES engine_test.cc LABEL unit
               LIBS dpmsr::reference dpmsr::optimized fmt::fmt)
