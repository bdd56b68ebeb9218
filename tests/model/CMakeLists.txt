# Unit tests of the model: rationals, digraphs, scenario format, validation.
dpmsr_add_test(NAME rational_test SOURCES rational_test.cc LABEL unit LIBS dpmsr::model GTest::gmock)
dpmsr_add_test(NAME digraph_test SOURCES digraph_test.cc LABEL unit LIBS dpmsr::model GTest::gmock)
# The scenario format: reading and writing, and the table of bad inputs
# (scenario_test_cases.h) refused by the reader and by validation.
dpmsr_add_test(NAME scenario_json_test
               SOURCES scenario_json_test.cc scenario_reader_errors_test.cc
                       scenario_validation_test.cc
               LABEL unit LIBS dpmsr::model dpmsr::test_support GTest::gmock)
# The name tables of the format's enums (model/names.h).
dpmsr_add_test(NAME names_test SOURCES names_test.cc LABEL unit LIBS dpmsr::model)
dpmsr_add_test(NAME random_test SOURCES random_test.cc LABEL unit LIBS dpmsr::model)
dpmsr_add_test(NAME graph_generator_test SOURCES graph_generator_test.cc LABEL unit LIBS dpmsr::model)
# Writing files whole (model/text_file.h): temporary and rename, modes,
# devices and links in place, the errors.
dpmsr_add_test(NAME text_file_test SOURCES text_file_test.cc LABEL unit LIBS dpmsr::model)
# SIGINT and SIGTERM recorded for the work loops to stop at a step boundary.
dpmsr_add_test(NAME interrupt_test SOURCES interrupt_test.cc LABEL unit LIBS dpmsr::model)
# Deep and huge inputs: the nesting limit, excerpts of long tokens.
dpmsr_add_test(NAME input_limits_test SOURCES input_limits_test.cc LABEL unit LIBS dpmsr::model)
