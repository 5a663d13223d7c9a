# The decomposed continuum under MPI (include/shaken/mpi/exchange.hpp): one program per
# scheme, run under `mpirun -np K` for K = 2 and 4 (oversubscribed on a 2-core machine; 3 ranks in
# tests/cli/mpi_hydro.sh; as root the
# documented way, OMPI_ALLOW_RUN_AS_ROOT and its confirmation). Built when shake is (the
# same SHAKEN_WITH_MPI decision, examples/shake/CMakeLists.txt).
get_property(_shake_mpi GLOBAL PROPERTY SHAKE_HAS_MPI)
if(NOT _shake_mpi)
  return()
endif()
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)
find_program(SHAKEN_MPIEXEC NAMES mpirun mpiexec REQUIRED)
# one program per scheme (test_decomposed.cpp: R, test_decomposed_m.cpp: M)
foreach(_scheme R M)
  if(_scheme STREQUAL "R")
    set(_exe mpi_decomposed_tests)
    set(_src test_decomposed.cpp)
  else()
    set(_exe mpi_decomposed_m_tests)
    set(_src test_decomposed_m.cpp)
  endif()
  add_executable(${_exe} ${_src})
  target_link_libraries(${_exe} PRIVATE shaken::shaken MPI::MPI_CXX shaken_warnings)
  foreach(_np 2 4)
    set(_name "mpi/scheme ${_scheme}: the decomposed continuum on ${_np} ranks equals the undecomposed one bit for bit")
    add_test(NAME "${_name}"
             COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
                     OMPI_MCA_mpi_yield_when_idle=0  # tests/cli/mpi_job.sh says why
                     ${SHAKEN_MPIEXEC} --oversubscribe --bind-to none -np ${_np} $<TARGET_FILE:${_exe}>)
    set_tests_properties("${_name}" PROPERTIES LABELS mpi TIMEOUT 300 PASS_REGULAR_EXPRESSION "all bit-identical")
  endforeach()
endforeach()

# The MPI header compiles on its own (the public-header check of tests/CMakeLists.txt
# leaves out shaken/mpi/, which needs MPI's headers).
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/selfcontained_mpi_exchange.cpp
     CONTENT "#include <shaken/mpi/exchange.hpp>\n#include <shaken/mpi/exchange.hpp>\n")
add_library(shaken_mpi_header_check OBJECT ${CMAKE_CURRENT_BINARY_DIR}/selfcontained_mpi_exchange.cpp)
target_link_libraries(shaken_mpi_header_check PRIVATE shaken::shaken MPI::MPI_CXX shaken_warnings)
