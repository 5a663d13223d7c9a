# Granular hydrodynamics: unit tests (label hydro) and long physics checks (label validation).
shaken_add_tests(hydro_model_tests LABEL hydro SOURCES test_model.cpp)
shaken_add_tests(hydro_solver_tests LABEL hydro SOURCES test_solver.cpp)
shaken_add_tests(hydro_physics_tests LABEL hydro
  SOURCES test_haff.cpp test_hydrostatic.cpp test_sound.cpp)
shaken_add_tests(hydro_dims_tests LABEL hydro SOURCES test_dims.cpp)
shaken_add_tests(hydro_stabilisation_tests LABEL hydro SOURCES test_stabilisation.cpp test_filter.cpp)
shaken_add_tests(hydro_horizontal_tests LABEL hydro SOURCES test_horizontal_dissipation.cpp)
shaken_add_tests(hydro_momentum_tests LABEL hydro SOURCES test_momentum.cpp test_smoothing_kernels.cpp)
shaken_add_tests(hydro_validation_tests LABEL validation SOURCES test_validation.cpp)
shaken_add_tests(hydro_muscl_tests LABEL hydro SOURCES test_riemann.cpp)
shaken_add_tests(hydro_muscl_kernel_tests LABEL hydro SOURCES test_muscl_kernels.cpp)
shaken_add_tests(hydro_m_vs_r_tests LABEL validation SOURCES test_m_vs_r.cpp)
shaken_add_tests(hydro_imex_validation_tests LABEL validation SOURCES test_imex_vs_explicit.cpp)
shaken_add_tests(hydro_watchdog_tests LABEL hydro SOURCES test_watchdog.cpp)
shaken_add_tests(hydro_start_tests LABEL hydro SOURCES test_start.cpp)
shaken_add_tests(hydro_policy_tests LABEL hydro SOURCES test_policies.cpp)
shaken_add_tests(hydro_imex_tests LABEL hydro SOURCES test_imex.cpp test_implicit_column.cpp test_imex_scheme.cpp)
shaken_add_tests(hydro_step_limit_tests LABEL hydro SOURCES test_step_limits.cpp)

# A wrong flux, limiter or stepper policy is refused by its concept (must not compile);
# the control case (valid policies, same file) must build.
function(hydro_policy_compile_case case regex)
  set(target hydro_policy_case_${case})
  add_library(${target} OBJECT EXCLUDE_FROM_ALL wrong_policy.cpp)
  target_link_libraries(${target} PRIVATE shaken::shaken shaken_warnings)
  target_compile_definitions(${target} PRIVATE HYDRO_CASE_${case}=1)
  add_test(NAME hydro.policy_compile.${case}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ${target})
  set_tests_properties(hydro.policy_compile.${case} PROPERTIES LABELS "hydro;compile"
                       RESOURCE_LOCK build_tree)
  if(regex)
    set_tests_properties(hydro.policy_compile.${case} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
  endif()
endfunction()
hydro_policy_compile_case(flux_not_a_flux "required expression .*R::flux")
hydro_policy_compile_case(limiter_not_a_limiter "required expression .*L::slope")
hydro_policy_compile_case(stepper_bad_table "satisfaction of .*SchemeStepper<Stepper>.* \\[with Stepper = ShortTable\\]")
hydro_policy_compile_case(control "")
