mnemo_test(test_slugsin SOURCES test_slugsin.cpp DEPS mnemo_io)
