shaken_add_tests(core_tests LABEL core
  SOURCES test_shaking.cpp test_plate.cpp test_layer.cpp test_error.cpp test_stall.cpp
          test_simd.cpp test_team.cpp test_exact_sum.cpp)
target_compile_definitions(core_tests PRIVATE SHAKEN_CMAKE_VERSION="${PROJECT_VERSION}")
