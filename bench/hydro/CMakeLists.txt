# Granular hydrodynamics benchmarks (cell updates per second).
shaken_add_benchmark(bench_hydro bench_hydro.cpp)
# Scheme M kernels alone (face fluxes, per-cell pass, whole step), SIMD vs scalar.
shaken_add_benchmark(bench_flux bench_flux.cpp)
# The decomposed continuum over MPI ranks (mpirun -np K bench_decomposed), if MPI is found.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI QUIET COMPONENTS CXX)
if(MPI_CXX_FOUND)
  shaken_add_benchmark(bench_decomposed bench_decomposed.cpp)
  target_link_libraries(bench_decomposed PRIVATE MPI::MPI_CXX)
endif()
