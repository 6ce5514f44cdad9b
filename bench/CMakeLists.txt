add_executable(mapsim_bench_render render_bench.cpp)
target_link_libraries(mapsim_bench_render PRIVATE mapsim_scenes mapsim_options benchmark::benchmark TBB::tbb)
