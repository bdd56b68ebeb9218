# The paper's numerical example (ctest label reproduce).
dpmsr_add_test(NAME paper_examples_test SOURCES paper_examples_test.cc LABEL reproduce
               LIBS dpmsr::reference dpmsr::test_support)
