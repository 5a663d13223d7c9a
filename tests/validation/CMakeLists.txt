# Long-run integrity (label `validation`, run by scripts/test.sh and CI): the MD reference
# layer for >= 1e7 events and the continuum column for the two Γ = 2.84 cases, 250 cycles on
# the production grid. The continuum cases are the longest tests (S = 8: 765 s, S = 50: 1435 s
# in the test build on the 2-core machine, 2026-12-14 rehearsal): COST makes ctest start them
# first, so that the rest of the label runs beside them, and TIMEOUT lifts the preset's
# 1800 s for them alone.
shaken_add_tests(long_run_tests LABEL validation PROPERTIES COST 10000 TIMEOUT 3600
                 SOURCES test_long_run_md.cpp test_long_run_hydro.cpp)
