# Granular hydrodynamics benchmarks (cell updates per second).
find_package(OpenMP)
shaken_add_benchmark(bench_hydro bench_hydro.cpp)
if(OpenMP_CXX_FOUND)
  target_link_libraries(bench_hydro PRIVATE OpenMP::OpenMP_CXX)
endif()
# Scheme M kernels alone (face fluxes, per-cell pass, whole step), SIMD vs scalar.
shaken_add_benchmark(bench_flux bench_flux.cpp)
