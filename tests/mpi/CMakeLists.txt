# The decomposed continuum under MPI (include/shaken/mpi/exchange.hpp): one program, run
# under `mpirun -np K` for K = 2 and 4 (oversubscribed on a 2-core machine; 3 ranks in
# tests/cli/mpi_hydro.sh; as root the
# documented way, OMPI_ALLOW_RUN_AS_ROOT and its confirmation). Built when shake is (the
# same SHAKEN_WITH_MPI decision, examples/shake/CMakeLists.txt).
get_property(_shake_mpi GLOBAL PROPERTY SHAKE_HAS_MPI)
if(NOT _shake_mpi)
  return()
endif()
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)
add_executable(mpi_decomposed_tests test_decomposed.cpp)
target_link_libraries(mpi_decomposed_tests PRIVATE shaken::shaken MPI::MPI_CXX shaken_warnings)
find_program(SHAKEN_MPIEXEC NAMES mpirun mpiexec REQUIRED)
foreach(_np 2 4)
  add_test(NAME "mpi/the decomposed continuum on ${_np} ranks equals the undecomposed one bit for bit"
           COMMAND ${CMAKE_COMMAND} -E env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
                   OMPI_MCA_mpi_yield_when_idle=0  # tests/cli/mpi_job.sh says why
                   ${SHAKEN_MPIEXEC} --oversubscribe --bind-to none -np ${_np} $<TARGET_FILE:mpi_decomposed_tests>)
  set_tests_properties("mpi/the decomposed continuum on ${_np} ranks equals the undecomposed one bit for bit"
                       PROPERTIES LABELS mpi TIMEOUT 300 PASS_REGULAR_EXPRESSION "all bit-identical")
endforeach()

# The MPI header compiles on its own (the public-header check of tests/CMakeLists.txt
# leaves out shaken/mpi/, which needs MPI's headers).
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/selfcontained_mpi_exchange.cpp
     CONTENT "#include <shaken/mpi/exchange.hpp>\n#include <shaken/mpi/exchange.hpp>\n")
add_library(shaken_mpi_header_check OBJECT ${CMAKE_CURRENT_BINARY_DIR}/selfcontained_mpi_exchange.cpp)
target_link_libraries(shaken_mpi_header_check PRIVATE shaken::shaken MPI::MPI_CXX shaken_warnings)
