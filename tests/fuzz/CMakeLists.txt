# libFuzzer harnesses for every parser of external input. Built only with clang
# (preset `fuzz`); each harness is also a ctest test labelled `fuzz` that runs a short
# smoke campaign from the corpus in this folder.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  return()
endif()
# A smoke run only (the campaigns of >= 1e6 executions are in docs/robustness.md).
set(SHAKEN_FUZZ_SECONDS 5 CACHE STRING "seconds per harness in the ctest smoke run")
function(shaken_add_fuzzer name corpus)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE shaken::shaken shaken_warnings)
  # -fno-sanitize-recover: a UBSan finding stops the campaign like an ASan one (by default
  # UBSan only prints and goes on, and a campaign would end "crash-free" regardless).
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined
                                         -fno-sanitize-recover=all -g -O1)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus_${corpus})
  add_test(NAME fuzz.${name}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
            sh -c "mkdir -p ${work} && exec $<TARGET_FILE:${name}> -max_total_time=${SHAKEN_FUZZ_SECONDS} -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus}")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz)
endfunction()
shaken_add_fuzzer(fuzz_csv csv)
shaken_add_fuzzer(fuzz_checkpoint checkpoint)
shaken_add_fuzzer(fuzz_state state)

# The shake command line and its resume manifest run.json (headers of examples/shake).
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
shaken_add_fuzzer(fuzz_options options)
target_link_libraries(fuzz_options PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(fuzz_options PRIVATE ${PROJECT_SOURCE_DIR}/examples/shake)
