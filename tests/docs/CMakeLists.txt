# Every `physics.md §N.M` cited in the sources and docs has a heading in docs/physics.md.
add_test(NAME "docs/physics citations"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_citations.sh ${PROJECT_SOURCE_DIR})
set_tests_properties("docs/physics citations" PROPERTIES LABELS docs TIMEOUT 60)
