# Event-driven MD benchmarks (rates defined in bench/RESULTS.md).
shaken_add_benchmark(bench_md_layer bench_md_layer.cpp)
shaken_add_benchmark(bench_md_bulk bench_md_bulk.cpp)
shaken_add_benchmark(bench_md_kernels bench_md_kernels.cpp)
# The fluid starts of the bulk boxes are cached next to the program (made on its first run).
target_compile_definitions(bench_md_bulk PRIVATE SHAKEN_BENCH_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}")
