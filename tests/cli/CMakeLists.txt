# Bad input to the `shake` command line: every case must exit non-zero with a message
# naming the parameter and its allowed range (never a crash or an uncaught exception).
if(NOT TARGET shake)
  return()
endif()
set(_expect ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(_n 0)
# shaken_cli_case(<exit code> <regex> <args...>)
function(shaken_cli_case code regex)
  math(EXPR n "${_n} + 1")
  set(_n ${n} PARENT_SCOPE)
  string(REPLACE ";" " " _args "${ARGN}")
  add_test(NAME "cli/bad input ${n}: shake ${_args}"
           COMMAND ${_expect} ${code} "${regex}" $<TARGET_FILE:shake> ${ARGN})
  set_tests_properties("cli/bad input ${n}: shake ${_args}" PROPERTIES LABELS cli TIMEOUT 60)
endfunction()

set(_tmp ${CMAKE_CURRENT_BINARY_DIR}/runs)
# Parameters out of range: exit 2, message "invalid parameter <name> = <value>: allowed <range>"
shaken_cli_case(2 "invalid parameter Gamma = -1: allowed \\(0, inf\\)" md --S 8 --Gamma -1 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter Gamma = 0: allowed \\(0, inf\\)" hydro --S 8 --Gamma 0 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter S = -8" hydro --S -8 --Gamma 2 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter fstar = 0" md --Gamma 5 --fstar 0 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter H = 0" md --S 8 --Gamma 5 --H 0 --out ${_tmp}/a)
shaken_cli_case(2 "exactly two of --S, --Gamma, --fstar" md --S 8 --out ${_tmp}/a)
shaken_cli_case(2 "exactly two of --S, --Gamma, --fstar" hydro --S 8 --Gamma 5 --fstar 1 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter S = nan" md --S nan --Gamma 5 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter Gamma = inf" hydro --S 8 --Gamma inf --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter e = 1.5: allowed \\(0, 1\\]" md --S 8 --Gamma 5 --e 1.5 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter e = 0: allowed \\(0, 1\\]" hydro --S 8 --Gamma 5 --e 0 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter cycles = 0" md --S 8 --Gamma 5 --cycles 0 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter transient = -1" hydro --S 8 --Gamma 5 --transient -1 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter phases = 0" hydro --S 8 --Gamma 5 --phases 0 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter dim = 4: allowed \\[1, 3\\]" md --S 8 --Gamma 5 --dim 4 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter grid-dim = 0: allowed \\[1, 3\\]" hydro --S 8 --Gamma 5 --grid-dim 0 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter scheme = Q: allowed R or M" hydro --S 8 --Gamma 5 --scheme Q --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter restitution = sticky" md --S 8 --Gamma 5 --restitution sticky --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter queue = list" md --S 8 --Gamma 5 --queue list --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter Lx = 0.5" md --S 8 --Gamma 5 --Lx 0.5 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter dz = -0.25" hydro --S 8 --Gamma 5 --dz -0.25 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter bin = 0" md --S 8 --Gamma 5 --bin 0 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter pressure-factor = three" hydro --S 8 --Gamma 5 --pressure-factor three --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter threads = 0: allowed \\[1, 256\\]" hydro --S 8 --Gamma 5 --threads 0 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter horizontal-dissipation = 0.5: allowed \\[0, 0.25\\]" hydro --S 8 --Gamma 5 --horizontal-dissipation 0.5 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter smoothing = maybe: allowed default, on or off" hydro --S 8 --Gamma 5 --smoothing maybe --out ${_tmp}/a)
# Scheme-R controls given with --scheme M are refused, not ignored
shaken_cli_case(2 "invalid parameter dissipation-at-walls = 0: allowed only with --scheme R" hydro --S 8 --Gamma 5 --scheme M --dissipation-at-walls 0 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter renormalise-mass = 0: allowed only with --scheme R" sweep --S 8 --Gammas 5 6 --scheme M --renormalise-mass 0 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter horizontal-dissipation = 0.1: allowed only with --scheme R" hydro --S 8 --Gamma 5 --scheme M --grid-dim 2 --horizontal-dissipation 0.1 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter compact-diffusion = 1: allowed only with --scheme R" hydro --S 8 --Gamma 5 --scheme M --compact-diffusion 1 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter ut-dissipation = 0.03: allowed only with --scheme R" hydro --S 8 --Gamma 5 --scheme M --ut-dissipation 0.03 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter ut-dissipation = 0.3: allowed \\[0, 0.25\\]" hydro --S 8 --Gamma 5 --ut-dissipation 0.3 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter t-sensor-dissipation = 0.25: allowed only with --scheme R" hydro --S 8 --Gamma 5 --scheme M --t-sensor-dissipation 0.25 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter conservative-smoothing = 0: allowed only with --scheme R" hydro --S 8 --Gamma 5 --scheme M --conservative-smoothing 0 --out ${_tmp}/a)
# The command line itself: unknown options, malformed numbers, missing subcommand (CLI11: exit 1xx)
shaken_cli_case(109 "The following argument was not expected: --frobnicate" md --S 8 --Gamma 5 --frobnicate)
shaken_cli_case(104 "Could not convert: --Gamma = abc" md --S 8 --Gamma abc)
shaken_cli_case(106 "A subcommand is required|subcommand is required")
shaken_cli_case(106 "A subcommand is required" fly)
# Resuming from a folder that holds no run: exit 3 (input/output), naming the folder
shaken_cli_case(3 "cannot open .*nonexistent_run" md --S 8 --Gamma 5 --resume ${_tmp}/nonexistent_run)
# Resuming a folder of the other method, and a corrupt checkpoint (written by the setup below)
file(MAKE_DIRECTORY ${_tmp}/hydro_run)
file(WRITE ${_tmp}/hydro_run/run.json "{\"method\": \"hydro\"}")
shaken_cli_case(3 "holds a 'hydro' run; resume it with .shake hydro --resume" md --resume ${_tmp}/hydro_run)
file(MAKE_DIRECTORY ${_tmp}/bad_json)
file(WRITE ${_tmp}/bad_json/run.json "{\"method\": \"md\", \"S\": ")
shaken_cli_case(3 "malformed .*bad_json/run.json" md --resume ${_tmp}/bad_json)
# Found by fuzz_options (tests/fuzz): shaking parameters that are each fine but give an
# infinite frequency, and run.json integers that nlohmann's get<int> would convert with
# undefined behaviour (1e20, -1 for the unsigned seed) or wrap (2^32 + 3 -> 3)
shaken_cli_case(2 "invalid parameter S/Gamma/fstar = .*allowed values giving a finite, non-zero plate frequency and amplitude"
                md --S 1e-300 --Gamma 1e300 --out ${_tmp}/a)
set(_md_json [=[{"method": "md", "S": 8.0, "Gamma": 28.3, "fstar": null, "H": 4.3, "e": 0.9, "transient": 30, "cycles": CYCLES, "phases": 8, "quick": false, "seed": SEED, "dim": DIM, "Lx": 22.0, "Ly": 22.0, "ceiling": 320.0, "bin": 0.5, "restitution": "velocity", "queue": "calendar"}]=])
foreach(_case "cycles;1e20;1;3;invalid parameter cycles = 1e\\+20: allowed an integer in"
              "dim;20;1;4294967299;invalid parameter dim = 4294967299: allowed an integer in"
              "seed;20;-1;3;invalid parameter seed = -1: allowed an integer in \\[0, 18446744073709551615\\]")
  list(GET _case 0 _name)
  list(GET _case 1 _cycles)
  list(GET _case 2 _seed)
  list(GET _case 3 _dim)
  list(GET _case 4 _regex)
  string(REPLACE "CYCLES" "${_cycles}" _j "${_md_json}")
  string(REPLACE "SEED" "${_seed}" _j "${_j}")
  string(REPLACE "DIM" "${_dim}" _j "${_j}")
  file(MAKE_DIRECTORY ${_tmp}/json_${_name})
  file(WRITE ${_tmp}/json_${_name}/run.json "${_j}")
  shaken_cli_case(2 "${_regex}" md --resume ${_tmp}/json_${_name})
endforeach()

# Checkpoint and resume: a real signal to a real process, then --resume; the result
# tables must be bit-identical to those of an uninterrupted run. The continuum cases run on
# the paper's grid, --dz 0.25, for cost (the production Δz = 0.125 costs about 5x; what is
# tested, checkpoint and resume, does not depend on the grid).
add_test(NAME "cli/resume after SIGTERM is bit-identical (hydro)"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume.sh $<TARGET_FILE:shake> TERM ${_tmp}/resume_hydro
                 hydro --S 8 --Gamma 56.5 --dz 0.25 --transient 30 --cycles 20)
add_test(NAME "cli/resume after SIGTERM is bit-identical (3-D hydro, horizontal r.m.s. series)"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume.sh $<TARGET_FILE:shake> TERM ${_tmp}/resume_hydro3
                 hydro --grid-dim 3 --S 8 --Gamma 2.84 --Lx 6 --Ly 6 --Lz 20 --dz 0.25 --transient 2 --cycles 3)
add_test(NAME "cli/resume after SIGINT is bit-identical (md)"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume.sh $<TARGET_FILE:shake> INT ${_tmp}/resume_md
                 md --S 8 --Gamma 28.3 --transient 30 --cycles 20)
# TIMEOUT: the hydro case takes 5 s in the test build and 242 s under ASan + UBSan (measured
# on the shared 2-core machine under load), so the limit leaves room for the sanitizer stage.
set_tests_properties("cli/resume after SIGTERM is bit-identical (hydro)"
                     "cli/resume after SIGTERM is bit-identical (3-D hydro, horizontal r.m.s. series)"
                     "cli/resume after SIGINT is bit-identical (md)"
                     PROPERTIES LABELS cli TIMEOUT 900 PASS_REGULAR_EXPRESSION "resume: bit-identical")
add_test(NAME "cli/corrupt or mismatched checkpoints are refused"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corrupt.sh $<TARGET_FILE:shake> ${_tmp}/corrupt)
set_tests_properties("cli/corrupt or mismatched checkpoints are refused" PROPERTIES LABELS cli
                     TIMEOUT 300 PASS_REGULAR_EXPRESSION "corrupt: refused")
# A run that faults: exit 1, the solver's reason and the last checkpoint, and on a grid finer
# than the paper's the known remedy (docs/hydro.md, known open problems). Scheme R on
# dz = 0.125 at S = 50, Gamma = 2.84 without the wall closure (and without the switched T
# dissipation and with the blend for the smoothing of u, i.e. [RC]'s form; all three are
# the other way by default) leaves [M/2, 2M] at f t = 1.14 (the 320-sigma column is needed:
# with Lz = 40 or 80 it does not fault; with the flux form of the smoothing of u it ran the
# 3 cycles). 6.5 s in the test build; label validation, so that it stays out of the
# sanitizer stage (about 50x slower).
add_test(NAME "cli/a continuum fault names its cause, the checkpoint and the remedy"
         COMMAND ${_expect} 1 "continuum fault: .*column mass .* left \\[M/2, 2M\\].*last good checkpoint: .*needs --dissipation-at-walls 1"
                 $<TARGET_FILE:shake> hydro --S 50 --Gamma 2.84 --dz 0.125 --transient 2 --cycles 1
                 --dissipation-at-walls 0 --t-sensor-dissipation 0 --conservative-smoothing 0
                 --out ${_tmp}/fault)
set_tests_properties("cli/a continuum fault names its cause, the checkpoint and the remedy"
                     PROPERTIES LABELS "cli;validation" TIMEOUT 300)
