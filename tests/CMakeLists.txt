find_package(doctest 2.4 REQUIRED CONFIG)
include(doctest)   # doctest_discover_tests

# One doctest main, shared by every test executable.
add_library(shaken_test_main OBJECT main.cpp)
target_link_libraries(shaken_test_main PUBLIC shaken::shaken doctest::doctest shaken_warnings)

# shaken_add_tests(<name> LABEL <label> SOURCES <files...>)
# One executable per library folder; ctest sees one test per doctest case, named
# "<label>/<case>" and labelled <label> (use label `validation` for long physics runs).
# shaken_add_tests(<exe> LABEL <label> [PROPERTIES <ctest properties>...] SOURCES <files>...)
# SHAKEN_BUILD_VALIDATION=OFF leaves out the executables labelled `validation` (the sanitize
# preset: it does not run them, and building them under ASan cost minutes of CI time).
option(SHAKEN_BUILD_VALIDATION "Build the long physics validation tests" ON)
option(SHAKEN_HEADER_CHECK "Compile every public header on its own" ON)
# doctest_discover_tests runs each test executable after it is linked (--list-test-cases);
# the compile-only presets strict-avx2/strict-avx512 build for an ISA level the host may
# not run (x86-64-v4 code on an AVX2 CPU would die of SIGILL there), so they turn it off.
option(SHAKEN_DISCOVER_TESTS "Register the doctest cases with ctest (runs the executables)" ON)
function(shaken_add_tests name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;PROPERTIES" ${ARGN})
  if(ARG_LABEL STREQUAL "validation" AND NOT SHAKEN_BUILD_VALIDATION)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE shaken_test_main shaken::shaken doctest::doctest
                                        shaken_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  # The long physics runs are built as users build `shake` (the demo preset's -O3), with the
  # assertions kept: the continuum column runs 1.5x faster than at the test build's -O2
  # (S = 50, Gamma = 2.84, 10 cycles: 25.1 against 37.9 CPU-s, Zen 5, same step count and
  # figures), which is most of the validation's time (docs/robustness.md §8).
  if(ARG_LABEL STREQUAL "validation")
    target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O3>)
  endif()
  # A ctest entry whose filter matches no test case would pass without running anything
  # (doctest exits 0; a ';' in a case name is a CMake list separator and cuts the filter):
  # its "test cases: 0" summary fails it instead.
  if(SHAKEN_DISCOVER_TESTS)
    doctest_discover_tests(${name} TEST_PREFIX "${ARG_LABEL}/" PROPERTIES LABELS ${ARG_LABEL}
                           FAIL_REGULAR_EXPRESSION "test cases: 0 [|]" ${ARG_PROPERTIES})
  endif()
endfunction()

# Every public header compiles on its own (one generated translation unit per header).
file(GLOB_RECURSE _headers RELATIVE ${PROJECT_SOURCE_DIR}/include
     CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/include/shaken/*.hpp)
list(FILTER _headers EXCLUDE REGEX "^shaken/mpi/")  # they need MPI: tests/mpi checks them
set(_tus)
foreach(h IN LISTS _headers)
  string(MAKE_C_IDENTIFIER ${h} id)
  set(tu ${CMAKE_CURRENT_BINARY_DIR}/selfcontained/${id}.cpp)
  file(CONFIGURE OUTPUT ${tu} CONTENT "#include <${h}>\n#include <${h}>\n")
  list(APPEND _tus ${tu})
endforeach()
if(SHAKEN_HEADER_CHECK)
  add_library(shaken_header_check OBJECT ${_tus})
  target_link_libraries(shaken_header_check PRIVATE shaken::shaken shaken_warnings)
endif()

foreach(dir core md hydro analysis io cli docs robustness mpi)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(compile)
add_subdirectory(fuzz)
add_subdirectory(downstream)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/validation/CMakeLists.txt)
  add_subdirectory(validation)
endif()
