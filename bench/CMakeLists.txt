find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS *_bench.cpp)
add_executable(og_bench ${bench_sources})
target_link_libraries(og_bench PRIVATE og_gallery og_app og_fractals og_options benchmark::benchmark)
target_link_libraries(og_bench PRIVATE og_occ)  # OpenCASCADE side by side in spline_bench.cpp
# scene3d_bench.cpp draws the bare OpenGL reference itself.
target_link_libraries(og_bench PRIVATE PkgConfig::EPOXY)
set_target_properties(og_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
