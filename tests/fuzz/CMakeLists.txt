# libFuzzer harnesses for every parser of external input. Built only with clang
# (preset `fuzz`); each harness is also a ctest test labelled `fuzz` that runs a short
# smoke campaign from the corpus in this folder.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  return()
endif()
set(SHAKEN_FUZZ_SECONDS 20 CACHE STRING "seconds per harness in the ctest smoke run")
function(shaken_add_fuzzer name corpus)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE shaken::shaken shaken_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -g -O1)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus_${corpus})
  add_test(NAME fuzz.${name}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
            sh -c "mkdir -p ${work} && exec $<TARGET_FILE:${name}> -max_total_time=${SHAKEN_FUZZ_SECONDS} -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus}")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz)
endfunction()
shaken_add_fuzzer(fuzz_csv csv)
shaken_add_fuzzer(fuzz_checkpoint checkpoint)
