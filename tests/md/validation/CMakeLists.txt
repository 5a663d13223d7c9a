# Long physics checks of the event-driven MD (label validation; physics.md §6.4-6.7).
shaken_add_tests(md_validation LABEL validation
  SOURCES test_equation_of_state.cpp test_haff.cpp test_gravity_long.cpp)
