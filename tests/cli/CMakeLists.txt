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
shaken_cli_case(2 "invalid parameter stepper = rk4: allowed explicit or imex" hydro --S 8 --Gamma 5 --scheme M --stepper rk4 --out ${_tmp}/a)
# The IMEX stepper is scheme M's: refused with scheme R (the default), in each command
shaken_cli_case(2 "invalid parameter stepper = imex: allowed explicit with --scheme R" hydro --S 8 --Gamma 5 --stepper imex --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter stepper = imex: allowed explicit with --scheme R" sweep --S 8 --Gammas 5 6 --stepper imex --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter stepper = imex: allowed explicit with --scheme R" reproduce --stepper imex --no-md --no-figures --out ${_tmp}/rp)
shaken_cli_case(2 "invalid parameter scheme = Q: allowed R or M" reproduce --scheme Q --no-md --no-figures --out ${_tmp}/rp)
# Scheme-R controls given with --scheme M are refused, not ignored
shaken_cli_case(2 "invalid parameter dissipation-at-walls = 0: allowed only with --scheme R" hydro --S 8 --Gamma 5 --scheme M --dissipation-at-walls 0 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter renormalise-mass = 0: allowed only with --scheme R" sweep --S 8 --Gammas 5 6 --scheme M --renormalise-mass 0 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter horizontal-dissipation = 0.1: allowed only with --scheme R" hydro --S 8 --Gamma 5 --scheme M --grid-dim 2 --horizontal-dissipation 0.1 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter compact-diffusion = 1: allowed only with --scheme R" hydro --S 8 --Gamma 5 --scheme M --compact-diffusion 1 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter ut-dissipation = 0.03: allowed only with --scheme R" hydro --S 8 --Gamma 5 --scheme M --ut-dissipation 0.03 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter ut-dissipation = 0.3: allowed \\[0, 0.25\\]" hydro --S 8 --Gamma 5 --ut-dissipation 0.3 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter t-sensor-dissipation = 0.25: allowed only with --scheme R" hydro --S 8 --Gamma 5 --scheme M --t-sensor-dissipation 0.25 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter conservative-smoothing = 0: allowed only with --scheme R" hydro --S 8 --Gamma 5 --scheme M --conservative-smoothing 0 --out ${_tmp}/a)
# The command line itself: unknown options, malformed numbers, missing subcommand (CLI11's
# message; exit 2 like every bad parameter, CLI11's own codes were 104-109)
shaken_cli_case(2 "The following argument was not expected: --frobnicate" md --S 8 --Gamma 5 --frobnicate)
shaken_cli_case(2 "Could not convert: --Gamma = abc" md --S 8 --Gamma abc)
shaken_cli_case(2 "A subcommand is required|subcommand is required")
shaken_cli_case(2 "A subcommand is required" fly)
# Resuming from a folder that holds no run: exit 3 (input/output), naming the folder
shaken_cli_case(3 "cannot open .*nonexistent_run" md --resume ${_tmp}/nonexistent_run)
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
# --queue heap runs with the velocity-dependent law only: a run.json pairing it with another
# law is refused like the command line (it ran on the calendar queue)
string(REPLACE "CYCLES" "1" _j "${_md_json}")
string(REPLACE "SEED" "1" _j "${_j}")
string(REPLACE "DIM" "1" _j "${_j}")
string(REPLACE "\"restitution\": \"velocity\", \"queue\": \"calendar\"" "\"restitution\": \"constant\", \"queue\": \"heap\"" _j "${_j}")
file(MAKE_DIRECTORY ${_tmp}/json_heap)
file(WRITE ${_tmp}/json_heap/run.json "${_j}")
shaken_cli_case(2 "invalid parameter queue = heap: allowed only calendar with --restitution constant" md --resume ${_tmp}/json_heap)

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
add_test(NAME "cli/resume after SIGTERM is bit-identical (hydro, scheme M, IMEX stepper)"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume.sh $<TARGET_FILE:shake> TERM ${_tmp}/resume_imex
                 hydro --scheme M --stepper imex --S 8 --Gamma 56.5 --dz 0.25 --transient 10 --cycles 5)
add_test(NAME "cli/resume after SIGINT is bit-identical (md)"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume.sh $<TARGET_FILE:shake> INT ${_tmp}/resume_md
                 md --S 8 --Gamma 28.3 --transient 30 --cycles 20)
# TIMEOUT: the hydro case takes 5 s in the test build and 242 s under ASan + UBSan (measured
# on the shared 2-core machine under load), so the limit leaves room for the sanitizer stage.
set_tests_properties("cli/resume after SIGTERM is bit-identical (hydro)"
                     "cli/resume after SIGTERM is bit-identical (3-D hydro, horizontal r.m.s. series)"
                     "cli/resume after SIGTERM is bit-identical (hydro, scheme M, IMEX stepper)"
                     "cli/resume after SIGINT is bit-identical (md)"
                     PROPERTIES LABELS cli TIMEOUT 900 PASS_REGULAR_EXPRESSION "resume: bit-identical")
# --stepper: the manifest names it and counts the steps by their limit (stepper.sh says which)
add_test(NAME "cli/--stepper imex runs scheme M's IMEX stepper, the manifest counts the steps by limit"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stepper.sh $<TARGET_FILE:shake> ${_tmp}/stepper
                 --S 8 --Gamma 5.68 --dz 0.25 --Lz 40 --transient 1 --cycles 1)
set_tests_properties("cli/--stepper imex runs scheme M's IMEX stepper, the manifest counts the steps by limit"
                     PROPERTIES LABELS cli TIMEOUT 300 PASS_REGULAR_EXPRESSION "stepper: ok")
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
         COMMAND sh -c "rm -rf \"$1\" && shift && exec \"$@\"" sh ${_tmp}/fault ${_expect} 1 "continuum fault: .*column mass .* left \\[M/2, 2M\\].*last good checkpoint: .*needs --dissipation-at-walls 1"
                 $<TARGET_FILE:shake> hydro --S 50 --Gamma 2.84 --dz 0.125 --transient 2 --cycles 1
                 --dissipation-at-walls 0 --t-sensor-dissipation 0 --conservative-smoothing 0
                 --out ${_tmp}/fault)
set_tests_properties("cli/a continuum fault names its cause, the checkpoint and the remedy"
                     PROPERTIES LABELS "cli;validation" TIMEOUT 300)

# --- Issue 26 (docs/robustness.md, "Classes of issue 26"). Runs that the old code started are
# kept tiny (a 4 x 4 MD box, a 20-sigma column, one transient and one sampled cycle).
set(_md_small --S 8 --Gamma 5 --Lx 4 --Ly 4 --transient 1 --cycles 1)
set(_hy_small --S 8 --Gamma 5 --Lz 20 --dz 0.25 --transient 1 --cycles 1)
# (2) count options validated with their range: --jobs 100000 aborted (std::thread failure ->
# terminate), --jobs -1 and NaN/negative --checkpoint-seconds were taken silently
shaken_cli_case(2 "invalid parameter jobs = 100000: allowed \\[1, 1024\\]" sweep ${_hy_small} --Gammas 5 --jobs 100000 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter jobs = -1: allowed \\[1, 1024\\]" reproduce --jobs -1 --no-md --no-hydro --no-sweeps --no-figures --out ${_tmp}/rp)
shaken_cli_case(2 "invalid parameter checkpoint-seconds = nan: allowed \\[0, 1e\\+09\\]" md ${_md_small} --checkpoint-seconds nan --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter checkpoint-seconds = -1: allowed \\[0, 1e\\+09\\]" hydro ${_hy_small} --checkpoint-seconds -1 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter threads = 2: allowed 1 with --grid-dim 1" hydro ${_hy_small} --threads 2 --out ${_tmp}/a)
shaken_add_tests(cli_tests LABEL cli SOURCES test_tasks.cpp test_cycle_driver.cpp)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(Threads REQUIRED)
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples/shake)
# (4a) integers read as decimal only: --cycles 010 ran 8 cycles (octal), 0x10 ran 16, a
# negative or too large seed wrapped or clamped to 2^64 - 1, --eT 2 was true
add_test(NAME "cli/--cycles 010 runs 10 sampled cycles (decimal, not octal)"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/manifest.sh $<TARGET_FILE:shake> ${_tmp}/octal
                 "\"sampled_cycles\": 10,?$" md --S 8 --Gamma 5 --Lx 4 --Ly 4 --transient 1 --cycles 010)
set_tests_properties("cli/--cycles 010 runs 10 sampled cycles (decimal, not octal)" PROPERTIES
                     LABELS cli TIMEOUT 120 PASS_REGULAR_EXPRESSION "manifest: ok")
shaken_cli_case(2 "invalid parameter cycles = 0x10: allowed a decimal integer in \\[1, 10000000\\]" md --S 8 --Gamma 5 --Lx 4 --Ly 4 --transient 1 --cycles 0x10 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter transient = 1e3: allowed a decimal integer in \\[0, 10000000\\]" hydro --S 8 --Gamma 5 --Lz 20 --dz 0.25 --transient 1e3 --cycles 1 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter seed = -1: allowed \\[0, 18446744073709551615\\]" md ${_md_small} --seed -1 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter seed = 18446744073709551616: allowed \\[0, 18446744073709551615\\]" md ${_md_small} --seed 18446744073709551616 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter eT = 2: allowed 1 or 0" hydro ${_hy_small} --eT 2 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter cycles = 200000: allowed \\[1, 125000\\] with --phases 8" md --S 8 --Gamma 5 --Lx 4 --Ly 4 --transient 1 --cycles 200000 --out ${_tmp}/a)
# (4b) options that contradict each other or would be ignored: refused naming both
shaken_cli_case(2 "invalid parameter S = 8: allowed only without --resume" md --resume ${_tmp}/nonexistent_run --S 8)
shaken_cli_case(2 "invalid parameter cycles = 5: allowed only without --quick" md --S 8 --Gamma 5 --Lx 4 --Ly 4 --quick --cycles 5 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter quick = true: allowed only without --full" reproduce --quick --full --no-md --no-hydro --no-sweeps --no-figures --out ${_tmp}/rp)
shaken_cli_case(2 "invalid parameter e = 0.5: allowed only 1 with --restitution elastic" md ${_md_small} --restitution elastic --e 0.5 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter queue = heap: allowed only calendar with --restitution constant" md ${_md_small} --restitution constant --queue heap --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter Gamma = 5: allowed only without --Gammas" sweep ${_hy_small} --Gammas 6 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter Gammas = 6: allowed distinct values" sweep --S 8 --Lz 20 --dz 0.25 --transient 1 --cycles 1 --Gammas 6 6 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter dx = 1: allowed only with --grid-dim 2 or 3" hydro ${_hy_small} --dx 1 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter Ly = 5: allowed only with --dim 3" md --S 8 --Gamma 5 --dim 2 --Lx 4 --Ly 5 --transient 1 --cycles 1 --out ${_tmp}/a)
# (4c) values that passed the checks and then failed deep inside, refused up front naming
# the user's option: 0 collisions (Gamma 1e300), std::bad_alloc or "vector larger than
# max_size()" (exit 1), internal names height, N, dx[0]
shaken_cli_case(2 "invalid parameter Gamma = 1e\\+300: allowed \\[0.0001, 10000\\]" md --S 8 --Gamma 1e300 --Lx 4 --Ly 4 --transient 1 --cycles 1 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter S = 1e\\+308: allowed \\[0.0001, 10000\\]" md --S 1e308 --Gamma 5 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter H = 1e\\+09: allowed a depth giving at most 1e\\+07 particles" md --S 8 --Gamma 5 --H 1e9 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter H = 1e-09: allowed a depth giving at least one particle" md ${_md_small} --H 1e-9 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter Lx\\*Ly\\*ceiling = 1.6e\\+13: allowed \\(0, 1e\\+08\\]" md ${_md_small} --ceiling 1e12 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter bin = 1e-12: allowed \\[0.00256, inf\\) with --ceiling 320 and --phases 8" md ${_md_small} --bin 1e-12 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter ceiling = 5: allowed \\[12.65, inf\\): the poured layer" md ${_md_small} --ceiling 5 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter dz = 1e-09: allowed \\[3.2e-05, inf\\) with --Lz 320" hydro --S 8 --Gamma 5 --dz 1e-9 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter dz = 0.125: allowed \\[1e\\+05, inf\\) with --Lz 1e\\+12" hydro --S 8 --Gamma 5 --Lz 1e12 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter dx = 3: allowed a divisor of --Lx 22" hydro --S 8 --Gamma 5 --grid-dim 2 --dx 3 --Lz 20 --dz 0.25 --out ${_tmp}/a)
# (4d) output folder problems: exit 3 with a message (filesystem_error, exit 1, before)
file(WRITE ${_tmp}/a_file "not a folder\n")
shaken_cli_case(3 "output folder .*a_file exists and is not a folder" md ${_md_small} --out ${_tmp}/a_file)
shaken_cli_case(3 "cannot create output folder .*a_file/sub: Not a directory" md ${_md_small} --out ${_tmp}/a_file/sub)
# /sys refuses new entries also to root (a chmod'ed folder would not stop root)
shaken_cli_case(3 "cannot create output folder /sys/kernel/shake_run" md ${_md_small} --out /sys/kernel/shake_run)
string(REPEAT "x" 300 _long)
shaken_cli_case(3 "the name x+\\.\\.\\. has 300 bytes, at most 255" md ${_md_small} --out ${_tmp}/${_long})
add_test(NAME "cli/a fresh run into a used folder is refused and leaves it as it was"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/rerun.sh $<TARGET_FILE:shake> ${_tmp}/rerun md ${_md_small})
set_tests_properties("cli/a fresh run into a used folder is refused and leaves it as it was"
                     PROPERTIES LABELS cli TIMEOUT 120 PASS_REGULAR_EXPRESSION "rerun: refused")
# (7) temporaries of killed writers are removed when the run is resumed
add_test(NAME "cli/stale checkpoint temporaries of dead writers are removed on resume"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/stale_tmp.sh $<TARGET_FILE:shake> ${_tmp}/stale)
set_tests_properties("cli/stale checkpoint temporaries of dead writers are removed on resume"
                     PROPERTIES LABELS cli TIMEOUT 300 PASS_REGULAR_EXPRESSION "stale temporaries: removed")
# (3) sweep: exact folder names; --resume continues every point in its own folder
add_test(NAME "cli/sweep folders are exact and sweep --resume is bit-identical"
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep.sh $<TARGET_FILE:shake> ${_tmp}/sweep)
set_tests_properties("cli/sweep folders are exact and sweep --resume is bit-identical"
                     PROPERTIES LABELS cli TIMEOUT 600 PASS_REGULAR_EXPRESSION "sweep: exact names, resumed bit-identical")
# (8) --version, and help texts that say what the options do (sweep's --out default; the
# reproduce flags were listed as "--no-md{false}")
add_test(NAME "cli/--version names the version and the git revision"
         COMMAND ${_expect} 0 "^shake \\(shaken\\) [0-9]+\\.[0-9]+\\.[0-9]+, git ([0-9a-f]+(-dirty)?|unknown)$" $<TARGET_FILE:shake> --version)
add_test(NAME "cli/sweep --help gives the sweep's --out default"
         COMMAND ${_expect} 0 "--out TEXT +output folder, one subfolder G<Gamma> per point \\(default: out/sweep/S<S>\\)"
                 $<TARGET_FILE:shake> sweep --help)
add_test(NAME "cli/reproduce --help lists --no-md as a plain flag"
         COMMAND ${_expect} 0 "--no-md +skip the MD runs" $<TARGET_FILE:shake> reproduce --help)
set_tests_properties("cli/--version names the version and the git revision"
                     "cli/sweep --help gives the sweep's --out default"
                     "cli/reproduce --help lists --no-md as a plain flag" PROPERTIES LABELS cli TIMEOUT 60)
# shaken_cli_script(<name> <script> <timeout> <regex>): tests/cli/<script> SHAKE WORK, passed
# when its last words match <regex>
function(shaken_cli_script name script timeout regex)
  get_filename_component(_work ${script} NAME_WE)
  add_test(NAME "cli/${name}" COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:shake> ${_tmp}/${_work})
  set_tests_properties("cli/${name}" PROPERTIES LABELS cli TIMEOUT ${timeout} PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
# (9) `mpirun -np K shake sweep` (examples/shake/ranks.hpp), if shake was built with MPI;
# a shake without it refuses to be several ranks (exit 2, not K copies of one sweep).
get_property(_shake_mpi GLOBAL PROPERTY SHAKE_HAS_MPI)
if(_shake_mpi)
  shaken_cli_script("mpirun sweeps write the one-process bytes and survive a stop or a killed rank"
                    mpi_sweep.sh 600 "mpi sweep: same bytes at -np 1, 2, 4")
  shaken_cli_script("mpirun shake hydro divides the grid and writes the one-process bytes, resumes on other ranks"
                    mpi_hydro.sh 600 "mpi hydro: same bytes at -np 2 and 4")
else()
  add_test(NAME "cli/a shake without MPI refuses to run as several ranks"
           COMMAND ${CMAKE_COMMAND} -E env OMPI_COMM_WORLD_SIZE=2
                   ${_expect} 2 "invalid parameter mpirun -np = 2: allowed 1: this shake was built without MPI"
                   $<TARGET_FILE:shake> sweep --S 8 --Gammas 5 6 --out ${_tmp}/nompi)
  set_tests_properties("cli/a shake without MPI refuses to run as several ranks" PROPERTIES LABELS cli TIMEOUT 60)
endif()
# (10) field snapshots in HDF5 with an XDMF index (examples/shake/fields.hpp), read back by
# h5py; a shake without HDF5 refuses --fields-every
shaken_cli_case(2 "invalid parameter fields-every = 2: allowed 0 with --grid-dim 1" hydro --S 8 --Gamma 5 --fields-every 2 --out ${_tmp}/a)
shaken_cli_case(2 "invalid parameter fields-every = -1: allowed \\[0, 1000000\\]" hydro --S 8 --Gamma 5 --grid-dim 2 --fields-every -1 --out ${_tmp}/a)
get_property(_shake_hdf5 GLOBAL PROPERTY SHAKE_HAS_HDF5)
if(_shake_hdf5)
  shaken_cli_script("field snapshots are the profiles' fields, ParaView's index is valid, resume is bit-identical"
                    fields.sh 300 "fields: snapshots are the profiles' fields, the index is valid, resume bit-identical")
  shaken_cli_script("H5MD particle snapshots are the profiles' particles without overlaps, resume is bit-identical"
                    particles.sh 300 "particles: H5MD snapshots are the profiles' particles, no overlaps, resume bit-identical")
else()
  shaken_cli_case(2 "invalid parameter fields-every = 2: allowed 0: this shake was built without HDF5"
                  hydro --S 8 --Gamma 5 --grid-dim 2 --fields-every 2 --out ${_tmp}/a)
  shaken_cli_case(2 "invalid parameter snapshots-every = 2: allowed 0: this shake was built without HDF5"
                  md --S 8 --Gamma 5 --Lx 4 --Ly 4 --snapshots-every 2 --out ${_tmp}/a)
endif()
shaken_cli_case(2 "invalid parameter snapshots-every = -3: allowed \\[0, 1000000\\]" md --S 8 --Gamma 5 --snapshots-every -3 --out ${_tmp}/a)
