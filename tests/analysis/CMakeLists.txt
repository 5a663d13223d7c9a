shaken_add_tests(analysis_tests LABEL analysis
  SOURCES test_spectrum.cpp test_zmax.cpp test_profile.cpp test_phase_average.cpp
          test_lateral.cpp test_binning.cpp test_pattern.cpp test_pattern_class.cpp)
