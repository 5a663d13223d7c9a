# Runs that never end and restored states trusted blindly (docs/robustness.md, section 7):
# `shake` driven as a user would, with signals and damaged checkpoints (label robustness).
if(NOT TARGET shake)
  return()
endif()
set(_stop ${CMAKE_CURRENT_SOURCE_DIR}/stop_within.sh)
set(_shake $<TARGET_FILE:shake>)
set(_tmp ${CMAKE_CURRENT_BINARY_DIR}/runs)
file(MAKE_DIRECTORY ${_tmp})
# shaken_stop_case(<name> <exit code> <seconds> <delay> <signals> <regex> <shake args...>)
function(shaken_stop_case name code limit delay signals regex)
  add_test(NAME "robustness/${name}"
           COMMAND ${_stop} --fresh ${_tmp}/${name} ${code} ${limit} ${delay} ${signals} "${regex}" ${_shake} ${ARGN}
                   --out ${_tmp}/${name})
  set_tests_properties("robustness/${name}" PROPERTIES LABELS robustness TIMEOUT 900)
endfunction()
# A SIGTERM in the middle of a long cycle (tens of seconds) is honoured within 5 s (2 s of
# grace for the cycle to end, then the engine's loop stops between two events or steps).
# The MD box is 200 x 200: at 100 x 100 the whole run (set-up and both cycles) took 6.7 s
# on an idle Zen 5 core, so its first cycle ended within the signal's 4 s + 2 s of grace
# and the run stopped at a checkpoint instead (2026-12-23).
shaken_stop_case(sigterm_md_long_cycle 130 5 4 1 "interrupted in the middle of a cycle"
                 md --S 50 --Gamma 2.84 --Lx 200 --Ly 200 --transient 1 --cycles 1)
shaken_stop_case(sigterm_hydro_long_cycle 130 5 4 1 "interrupted in the middle of a cycle"
                 hydro --S 8 --Gamma 5.68 --grid-dim 3 --dz 0.25 --transient 1 --cycles 1)
# A second signal ends the run at once.
shaken_stop_case(second_signal 130 1 4 2 ""
                 hydro --S 8 --Gamma 5.68 --grid-dim 3 --dz 0.25 --transient 1 --cycles 1)
# The reference layer with constant e = 0.3 and no collapse guard collapses as it settles
# (pair collisions at one instant, t = 0.21, before the first cycle ends): the watchdog
# stops the run (status 5) naming the collisions and particles, and frees the folder.
shaken_stop_case(stalled_md 5 600 0 0
                 "MD stalled at t = .*: 4194304 events advanced the clock by .*[1-9][0-9]* pair, .*particles of the next events .count.: [0-9]+ .[0-9]+.*no checkpoint was written.*takes a fresh run"
                 md --S 8 --Gamma 56.5 --restitution constant --e 0.3 --collapse-speed 0)
# The same with the default guard runs past it (80 cycles).
shaken_stop_case(constant_e_with_guard 0 600 0 0 "shake md: S8_G56.5"
                 md --S 8 --Gamma 56.5 --restitution constant --transient 60 --cycles 20)
add_test(NAME "robustness/damaged states in valid checkpoints are refused"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/damaged_state.sh ${_shake} ${_tmp}/damaged)
set_tests_properties("robustness/damaged states in valid checkpoints are refused" PROPERTIES
                     LABELS robustness TIMEOUT 600 PASS_REGULAR_EXPRESSION "damaged states: refused")
shaken_add_tests(robustness_tests LABEL robustness SOURCES test_last_good.cpp)
find_package(nlohmann_json 3 CONFIG REQUIRED)
target_link_libraries(robustness_tests PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(robustness_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples/shake)
