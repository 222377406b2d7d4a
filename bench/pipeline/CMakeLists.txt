candela_add_bench(bench_pipeline SOURCES pipeline_bench.cpp)
candela_add_bench(bench_fragment_stage SOURCES fragment_bench.cpp)
candela_add_bench(bench_pixel_rect SOURCES pixel_rect_bench.cpp) # pixel rectangles
