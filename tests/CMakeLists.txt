# One GoogleTest binary per folder of tests/ (mirroring src/); GL tests carry the label "gl".
find_package(GTest REQUIRED)
include(GoogleTest)

function(og_test_folder folder library)
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*_test.cpp)
  if(NOT OG_OCC_FOUND)
    list(FILTER sources EXCLUDE REGEX "/occ_[a-z_]*_test\\.cpp$")
  endif()
  if(NOT OG_WITH_WINDOW)
    list(FILTER sources EXCLUDE REGEX "/viewer_test\\.cpp$")
  endif()
  if(NOT sources)
    return()
  endif()
  add_executable(og_${folder}_tests ${sources})
  target_link_libraries(og_${folder}_tests PRIVATE ${library} og_options GTest::gtest_main)
  target_compile_definitions(og_${folder}_tests PRIVATE
    OG_SOURCE_DIR="${PROJECT_SOURCE_DIR}" OG_BINARY_DIR="${PROJECT_BINARY_DIR}"
    OG_EXE="$<TARGET_FILE:og>")
  if(folder STREQUAL "app")
    target_link_libraries(og_${folder}_tests PRIVATE og_gallery)
  endif()
  # No og.ini of the user's changes a test (the working folder, build/tests, has none).
  gtest_discover_tests(og_${folder}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder}
    ENVIRONMENT XDG_CONFIG_HOME=${PROJECT_BINARY_DIR}/tests/no-config)
endfunction()

# Each folder's tests link only their own layer (and what it uses).
og_test_folder(core og_core)
og_test_folder(fractals og_fractals)
og_test_folder(draw og_draw)
og_test_folder(geo2d og_geometry)
og_test_folder(canvas og_geometry)
og_test_folder(geo3d og_geometry)
og_test_folder(curves og_geometry)
if(OG_OCC_FOUND)
  target_link_libraries(og_curves_tests PRIVATE og_occ)  # the differential test against OpenCASCADE
endif()
og_test_folder(freeform og_geometry)
if(OG_OCC_FOUND)
  target_link_libraries(og_freeform_tests PRIVATE og_occ)  # surfaces against OpenCASCADE too
endif()
og_test_folder(kinematics og_geometry)
og_test_folder(solids og_solids)
og_test_folder(geometry og_geometry)  # the whole layer: near-degenerate constructions of every class
og_test_folder(projective og_geometry)
og_test_folder(descriptive og_geometry)
og_test_folder(surfaces og_geometry)
og_test_folder(render og_render)
find_package(ZLIB REQUIRED)
target_link_libraries(og_render_tests PRIVATE ZLIB::ZLIB)  # reading compressed PDF streams
# Reading the mesh files back: assimp, and tinygltf (header only, with nlohmann-json) for glTF.
target_link_libraries(og_render_tests PRIVATE PkgConfig::ASSIMP nlohmann_json::nlohmann_json)
og_test_folder(app og_app)

# The installation, moved away from the source and build trees: og render, og run FILE.cpp and a
# CMake project against find_package( opengeom ); the Debian package the same way.
if(OG_INSTALL)
  add_test(NAME install COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-install ${PROJECT_BINARY_DIR})
  set_tests_properties(install PROPERTIES LABELS install TIMEOUT 900)
endif()

# The interactive gallery page in headless Chromium: no console errors, search, loops, 3D viewers.
add_test(NAME gallery_browser COMMAND ${PROJECT_SOURCE_DIR}/scripts/test-gallery-browser ${PROJECT_BINARY_DIR})
# Alone: beside the installation test's builds, Chromium's software WebGL misses its time budget.
set_tests_properties(gallery_browser PROPERTIES LABELS browser TIMEOUT 300 RUN_SERIAL TRUE)

# The class reference: Doxygen finds no public class without its documentation comment.
add_test(NAME reference COMMAND ${PROJECT_SOURCE_DIR}/scripts/reference --check ${PROJECT_BINARY_DIR}/reference-check)
set_tests_properties(reference PROPERTIES LABELS docs TIMEOUT 300)

add_subdirectory(fuzz)  # the fuzz harnesses replaying their corpora (libFuzzer runs: scripts/fuzz)
