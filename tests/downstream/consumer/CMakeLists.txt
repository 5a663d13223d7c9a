cmake_minimum_required(VERSION 3.25)
project(shaken_consumer LANGUAGES CXX)
set(CONSUME_VIA "find_package" CACHE STRING "find_package or add_subdirectory")
# the physics checks run a few 10^5 MD events: optimise unless told otherwise
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(CONSUME_VIA STREQUAL "find_package")
  find_package(shaken 0.1 CONFIG REQUIRED)
elseif(CONSUME_VIA STREQUAL "add_subdirectory")
  add_subdirectory(${SHAKEN_SOURCE_DIR} ${CMAKE_BINARY_DIR}/shaken)
  # shaken is not the top-level project here: it must not build its own tests.
  if(TARGET core_tests OR TARGET shaken_test_main)
    message(FATAL_ERROR "shaken built its tests although it is not the top-level project")
  endif()
else()
  message(FATAL_ERROR "CONSUME_VIA must be find_package or add_subdirectory")
endif()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE shaken::shaken)
target_compile_definitions(consumer PRIVATE CONSUME_VIA="${CONSUME_VIA}")
