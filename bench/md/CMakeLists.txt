# Event-driven MD benchmarks (rates defined in bench/RESULTS.md).
shaken_add_benchmark(bench_md_layer bench_md_layer.cpp)
shaken_add_benchmark(bench_md_bulk bench_md_bulk.cpp)
shaken_add_benchmark(bench_md_kernels bench_md_kernels.cpp)
