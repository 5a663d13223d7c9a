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
target_link_libraries(shaken INTERFACE Eigen3::Eigen xsimd)

# Warning flags for the project's own targets only (never forced on consumers).
add_library(shaken_warnings INTERFACE)
target_compile_options(shaken_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${SHAKEN_WERROR}>:-Werror>)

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
