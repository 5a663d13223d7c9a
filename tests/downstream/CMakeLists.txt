# Downstream consumers: a tiny separate CMake project (consumer/) that uses shaken
#  (a) through find_package(shaken CONFIG) after a staged `cmake --install` of this
#      build tree into <build>/stage, and
#  (b) through add_subdirectory(<shaken source>).
# ctest configures, builds and runs each with `ctest --build-and-test`. The consumer composes
# the MD simulator with a walls policy and a restitution law of its own (consumer/lid.hpp)
# and checks energy, dissipation and force balances; it prints the success line the
# regular expressions below require only if every check passed (a PASS_REGULAR_EXPRESSION
# test ignores the exit code, so the line is the verdict).
set(_stage ${PROJECT_BINARY_DIR}/stage)
set(_gen_opts --build-generator ${CMAKE_GENERATOR})

add_test(NAME downstream.install
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${_stage})
set_tests_properties(downstream.install PROPERTIES FIXTURES_SETUP shaken_staged
                     LABELS downstream)

add_test(NAME downstream.find_package
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
          ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/find_package
          ${_gen_opts} --build-noclean
          --build-options -DCONSUME_VIA=find_package -DCMAKE_PREFIX_PATH=${_stage}
                          -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON
          --test-command consumer)
set_tests_properties(downstream.find_package PROPERTIES FIXTURES_REQUIRED shaken_staged
  LABELS downstream PASS_REGULAR_EXPRESSION
  "consumer: N = 2311 via find_package [^\n]*; own walls and restitution: all checks passed")

add_test(NAME downstream.add_subdirectory
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
          ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${CMAKE_CURRENT_BINARY_DIR}/add_subdirectory
          ${_gen_opts} --build-noclean
          --build-options -DCONSUME_VIA=add_subdirectory -DSHAKEN_SOURCE_DIR=${PROJECT_SOURCE_DIR}
          --test-command consumer)
set_tests_properties(downstream.add_subdirectory PROPERTIES
  LABELS downstream PASS_REGULAR_EXPRESSION
  "consumer: N = 2311 via add_subdirectory [^\n]*; own walls and restitution: all checks passed")
