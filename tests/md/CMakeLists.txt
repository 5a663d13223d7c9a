# Event-driven MD: kernel unit tests and fast simulator tests (label md).
shaken_add_tests(md_tests LABEL md
  SOURCES test_collide.cpp test_predict_pair.cpp test_predict_walls.cpp test_queue.cpp
          test_cells_pour.cpp test_sample.cpp test_simulator.cpp test_gravity.cpp
          test_event_order.cpp test_neighbour_lists.cpp)
shaken_add_tests(md_watchdog_tests LABEL md SOURCES test_watchdog.cpp test_restore.cpp)
add_subdirectory(validation)
