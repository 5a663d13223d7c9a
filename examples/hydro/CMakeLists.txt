# Granular hydrodynamics examples.
add_executable(hydro_column hydro_column.cpp)
target_link_libraries(hydro_column PRIVATE shaken::shaken shaken_warnings)
