find_package(benchmark REQUIRED CONFIG)

# shaken_add_benchmark(<name> <sources...>): a Google Benchmark program, and a ctest test
# labelled `bench` that runs it (the `bench` workflow preset) and writes <name>.json.
function(shaken_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE shaken::shaken benchmark::benchmark shaken_warnings)
  add_test(NAME bench.${name}
           COMMAND ${name} --benchmark_out=${CMAKE_CURRENT_BINARY_DIR}/${name}.json
                           --benchmark_out_format=json)
  set_tests_properties(bench.${name} PROPERTIES LABELS bench RUN_SERIAL ON)
endfunction()

shaken_add_benchmark(bench_core bench_core.cpp)

# Each library area adds its benchmark programs in its own folder.
foreach(dir md hydro analysis)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
