# Unit tests of the exact engine.
dpmsr_add_test(NAME trimming_test SOURCES trimming_test.cc LABEL unit LIBS dpmsr::reference)
dpmsr_add_test(NAME exact_engine_test SOURCES exact_engine_test.cc LABEL unit LIBS dpmsr::reference)
