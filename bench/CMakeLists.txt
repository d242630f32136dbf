find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS *_bench.cpp)
add_executable(og_bench ${bench_sources})
target_link_libraries(og_bench PRIVATE og_gallery og_app og_fractals og_options benchmark::benchmark)
target_link_libraries(og_bench PRIVATE og_occ)  # OpenCASCADE side by side in spline_bench.cpp
set_target_properties(og_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
