# Granular hydrodynamics: unit tests (label hydro) and long physics checks (label validation).
shaken_add_tests(hydro_model_tests LABEL hydro SOURCES test_model.cpp)
