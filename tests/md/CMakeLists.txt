# Event-driven MD: kernel unit tests and fast simulator tests (label md).
shaken_add_tests(md_tests LABEL md
  SOURCES test_collide.cpp test_predict_pair.cpp test_predict_walls.cpp test_queue.cpp
          test_cells_pour.cpp test_sample.cpp test_simulator.cpp test_gravity.cpp
          test_event_order.cpp test_neighbour_lists.cpp test_pair_kernel.cpp test_walls.cpp
          test_sampling.cpp
          test_neighbour_search.cpp)
shaken_add_tests(md_watchdog_tests LABEL md SOURCES test_watchdog.cpp test_restore.cpp)
# test_restore compares the configuration check's worst overlap with a brute-force scan bit
# for bit; uncontracted arithmetic makes both loops round alike whatever -march enables. The
# whole target: check_configuration is also instantiated in test_watchdog.cpp, and the
# linker keeps one of the two instances.
target_compile_options(md_watchdog_tests PRIVATE -ffp-contract=off)
add_subdirectory(validation)
