# Granular hydrodynamics benchmarks (cell updates per second).
shaken_add_benchmark(bench_hydro bench_hydro.cpp)
# Scheme M kernels alone (face fluxes, per-cell pass, whole step), SIMD vs scalar.
shaken_add_benchmark(bench_flux bench_flux.cpp)
