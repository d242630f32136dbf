find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS *_bench.cpp)
if(NOT OG_OCC_FOUND)
  list(FILTER bench_sources EXCLUDE REGEX "/(spline|surface)_bench\\.cpp$")
endif()
add_executable(og_bench ${bench_sources})
target_link_libraries(og_bench PRIVATE og_gallery og_app og_fractals og_options benchmark::benchmark)
if(OG_OCC_FOUND)
  target_link_libraries(og_bench PRIVATE og_occ)  # OpenCASCADE side by side in spline_bench.cpp and surface_bench.cpp
endif()
target_link_libraries(og_bench PRIVATE PkgConfig::ASSIMP)  # assimp's exporter beside ours in export_bench.cpp
# CGAL used plainly beside the solids (solids_cgal_peer.cpp, the one CGAL file of the benchmarks).
target_sources(og_bench PRIVATE solids_cgal_peer.cpp)
target_link_libraries(og_bench PRIVATE CGAL::CGAL)
# scene3d_bench.cpp draws the bare OpenGL reference itself.
target_link_libraries(og_bench PRIVATE PkgConfig::EPOXY)
set_target_properties(og_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# cpu_renderer_bench.cpp renders the peer figures of bench/scenes/ as user scenes, which resolve
# the library's symbols from this program, as they do from og (tools/CMakeLists.txt).
target_compile_definitions(og_bench PRIVATE OG_BENCH_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
set(og_bench_archives)
foreach(layer IN ITEMS og_app og_render og_solids og_geometry og_draw og_fractals og_core)
  list(APPEND og_bench_archives $<TARGET_FILE:${layer}>)
endforeach()
target_link_options(og_bench PRIVATE "LINKER:--whole-archive" ${og_bench_archives} "LINKER:--no-whole-archive")
set_target_properties(og_bench PROPERTIES ENABLE_EXPORTS ON)
add_dependencies(og_bench og)  # scene_worker_bench.cpp starts og as the scene worker
# The surface benchmark runs once in the test suite, ours beside OpenCASCADE's, so that CI builds
# and runs it; the figures are in bench/README.md (no timing is asserted).
if(OG_BUILD_TESTS AND OG_OCC_FOUND)
  add_test(NAME og_bench_surfaces COMMAND og_bench --benchmark_min_time=0.01
    "--benchmark_filter=Og_Grid/rational:1/normals:1/threads:1|Occ_SurfaceAdaptor_D1Normals/rational:1/threads:1")
  set_tests_properties(og_bench_surfaces PROPERTIES LABELS bench TIMEOUT 120)
endif()
