shaken_add_tests(io_tests LABEL io SOURCES test_csv.cpp test_atomic.cpp test_checkpoint.cpp test_engine_state.cpp)
