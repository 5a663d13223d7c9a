# Long-run integrity (label `validation`, run by scripts/test.sh and CI): the MD reference
# layer for >= 1e7 events and the continuum column for the longest case of the study.
# (The validation test preset allows 1800 s per test.)
shaken_add_tests(long_run_tests LABEL validation SOURCES test_long_run_md.cpp test_long_run_hydro.cpp)
