cmake_minimum_required(VERSION 3.25)
project(shaken VERSION 0.1.0
        DESCRIPTION "Vertically oscillated granular layers: event-driven MD and granular hydrodynamics"
        LANGUAGES CXX)

include(GNUInstallDirs)

option(SHAKEN_BUILD_TESTS      "Build the test suite"        ${PROJECT_IS_TOP_LEVEL})
option(SHAKEN_BUILD_BENCHMARKS "Build the benchmarks"        ${PROJECT_IS_TOP_LEVEL})
option(SHAKEN_BUILD_EXAMPLES   "Build the examples and shake" ${PROJECT_IS_TOP_LEVEL})
option(SHAKEN_INSTALL          "Generate install rules"      ${PROJECT_IS_TOP_LEVEL})
option(SHAKEN_WERROR           "Warnings are errors for shaken's own targets" ${PROJECT_IS_TOP_LEVEL})

include(cmake/shakenDependencies.cmake)

# ---------------------------------------------------------------- the library
add_library(shaken INTERFACE)
add_library(shaken::shaken ALIAS shaken)
target_compile_features(shaken INTERFACE cxx_std_20)
target_include_directories(shaken INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(shaken INTERFACE Eigen3::Eigen xsimd Threads::Threads)

# The instruction set of the project's own targets (never forced on consumers): `native`
# for the presets a user runs, a fixed level (x86-64-v3 = AVX2, x86-64-v4 = AVX-512) where
# a build must mean the same on every CPU (scripts/test.sh).
set(SHAKEN_MARCH "" CACHE STRING
    "-march= of shaken's own targets (native, x86-64-v3, x86-64-v4, ...; empty: compiler default)")
if(PROJECT_IS_TOP_LEVEL AND SHAKEN_MARCH)
  add_compile_options(-march=${SHAKEN_MARCH})
endif()

# Warning flags for the project's own targets only (never forced on consumers).
#
# GCC's flow-sensitive warnings are computed after inlining and vectorisation, so whether
# they fire depends on the instruction set and on instrumentation: with -march=native they
# change with the CPU the build meets (GCC 12, -march=native on a Zen 5 host under ASan:
# -Wmaybe-uninitialized in std::variant's destructor, not on a Zen 3 host), and under the
# sanitizers they misfire. So they are never errors where the verdict must not depend on the
# CPU: by default (SHAKEN_FLOW_WARNINGS_FATAL=OFF: every preset but the strict ones, and the
# test build of scripts/test.sh) they stay warnings (that script counts them in its log). The presets
# strict-avx2 and strict-avx512 make them errors at a fixed level, compile only, for a
# developer who wants to see them at the other level (docs/robustness.md, section 7).
option(SHAKEN_FLOW_WARNINGS_FATAL
       "GCC's flow-sensitive warnings (maybe-uninitialized, array-bounds, ...) are errors"
       OFF)
set(SHAKEN_FLOW_WARNINGS maybe-uninitialized array-bounds stringop-overflow stringop-overread
    restrict free-nonheap-object dangling-pointer use-after-free)
add_library(shaken_warnings INTERFACE)
target_compile_options(shaken_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${SHAKEN_WERROR}>:-Werror>)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND SHAKEN_WERROR AND NOT SHAKEN_FLOW_WARNINGS_FATAL)
  list(TRANSFORM SHAKEN_FLOW_WARNINGS PREPEND "-Wno-error=" OUTPUT_VARIABLE _flow_flags)
  target_compile_options(shaken_warnings INTERFACE ${_flow_flags})
endif()

# --------------------------------------------------------------- own targets
if(PROJECT_IS_TOP_LEVEL)
  enable_testing()   # tests, the demo run and the benchmark run are all ctest tests
endif()
if(SHAKEN_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SHAKEN_BUILD_TESTS)
  add_subdirectory(tests)   # after examples: tests/cli drives `shake`
endif()
if(SHAKEN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# ------------------------------------------------------------------- install
if(SHAKEN_INSTALL)
  include(CMakePackageConfigHelpers)
  set(SHAKEN_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/shaken)
  install(TARGETS shaken EXPORT shakenTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT shakenTargets NAMESPACE shaken:: DESTINATION ${SHAKEN_CMAKE_DIR})
  configure_package_config_file(cmake/shakenConfig.cmake.in
    ${PROJECT_BINARY_DIR}/shakenConfig.cmake INSTALL_DESTINATION ${SHAKEN_CMAKE_DIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/shakenConfigVersion.cmake
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/shakenConfig.cmake
                ${PROJECT_BINARY_DIR}/shakenConfigVersion.cmake
                cmake/shakenDependencies.cmake
          DESTINATION ${SHAKEN_CMAKE_DIR})
endif()
