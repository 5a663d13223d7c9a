# Compile-time tests.
# 1. static_checks.cpp: static_asserts over the dimension traits; it is part of the build,
#    so a broken trait breaks the build.
# 2. must_not_compile.cpp: one case per SHAKEN_CASE value. For each case, ctest builds an
#    EXCLUDE_FROM_ALL target and passes only if the compiler rejects the code with the
#    expected diagnostic (PASS_REGULAR_EXPRESSION), so a weakened type check, or a
#    case that fails for an unrelated reason, turns the suite red. Case "control" is the
#    same file with valid code and must compile, which proves the harness can pass.
add_library(shaken_static_checks OBJECT static_checks.cpp)
target_link_libraries(shaken_static_checks PRIVATE shaken::shaken shaken_warnings)

# shaken_must_not_compile(<case> <regex>): the case's expected diagnostic.
function(shaken_must_not_compile case regex)
  set(target shaken_must_not_compile_${case})
  add_library(${target} OBJECT EXCLUDE_FROM_ALL must_not_compile.cpp)
  target_link_libraries(${target} PRIVATE shaken::shaken shaken_warnings)
  target_compile_definitions(${target} PRIVATE SHAKEN_CASE_${case}=1)
  add_test(NAME compile.must_not_compile.${case}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ${target})
  set_tests_properties(compile.must_not_compile.${case} PROPERTIES
    PASS_REGULAR_EXPRESSION "${regex}" LABELS compile RESOURCE_LOCK build_tree)
endfunction()

set(_unsatisfied "constraints not satisfied|SpatialDimension")
shaken_must_not_compile(dim0_vec        "${_unsatisfied}")
shaken_must_not_compile(dim4_vec        "${_unsatisfied}")
shaken_must_not_compile(dim0_traits     "${_unsatisfied}")
shaken_must_not_compile(dim4_layer      "${_unsatisfied}")
shaken_must_not_compile(dim_negative_up "${_unsatisfied}")

# The harness's positive control: the same file, valid case, must build.
add_library(shaken_must_compile_control OBJECT EXCLUDE_FROM_ALL must_not_compile.cpp)
target_link_libraries(shaken_must_compile_control PRIVATE shaken::shaken shaken_warnings)
target_compile_definitions(shaken_must_compile_control PRIVATE SHAKEN_CASE_control=1)
add_test(NAME compile.must_compile.control
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target shaken_must_compile_control)
set_tests_properties(compile.must_compile.control PROPERTIES LABELS compile
                     RESOURCE_LOCK build_tree)

# Later libraries add their own must-not-compile cases (e.g. a wrong policy type) here.
include(${CMAKE_CURRENT_SOURCE_DIR}/policy_cases.cmake OPTIONAL)
