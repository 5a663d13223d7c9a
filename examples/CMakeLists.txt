# Small programs a newcomer reads first, and the `shake` command line.
add_executable(shaking_parameters shaking_parameters.cpp)
target_link_libraries(shaking_parameters PRIVATE shaken::shaken shaken_warnings)

# The main job (scripts/run.sh, workflow preset `demo`) is a ctest test labelled `demo`.
add_test(NAME demo.shaking_parameters COMMAND shaking_parameters)
set_tests_properties(demo.shaking_parameters PROPERTIES LABELS demo)

foreach(dir md hydro shake)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
