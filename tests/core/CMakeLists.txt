mnemo_test(test_slugsin SOURCES test_slugsin.cpp DEPS mnemo_io)
mnemo_test(test_aut SOURCES test_aut.cpp DEPS mnemo_io)
mnemo_test(test_controller_formats SOURCES test_controller_formats.cpp DEPS mnemo_io)
mnemo_test(test_formula SOURCES test_formula.cpp DEPS mnemo_formula)
