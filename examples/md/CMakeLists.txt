# Event-driven MD example: a small vibrated layer and its density profile.
add_executable(md_vibrated_layer vibrated_layer.cpp)
target_link_libraries(md_vibrated_layer PRIVATE shaken::shaken shaken_warnings)
add_test(NAME demo.md_vibrated_layer COMMAND md_vibrated_layer)
set_tests_properties(demo.md_vibrated_layer PROPERTIES LABELS demo)
