# One library a layer; a layer links only the layers above it (docs/ARCHITECTURE.md).
function(og_layer name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${ARGN})
  add_library(og_${name} STATIC ${sources})
  add_library(og::${name} ALIAS og_${name})
  add_library(opengeom::${name} ALIAS og_${name})  # the name an installed opengeom gives it
  set_target_properties(og_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(og_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/opengeom>)
  target_link_libraries(og_${name} PRIVATE og_options)
endfunction()

og_layer(core core/*.cpp)
target_link_libraries(og_core PRIVATE Eigen3::Eigen)
# Installation finds an installed prefix from the program; else it falls back to the build tree.
set_source_files_properties(core/installation.cpp PROPERTIES COMPILE_DEFINITIONS
  "OG_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";OG_BINARY_DIR=\"${PROJECT_BINARY_DIR}\";OG_CXX_COMPILER=\"${CMAKE_CXX_COMPILER}\"")

include(${CMAKE_CURRENT_SOURCE_DIR}/fractals.cmake)

og_layer(draw draw/*.cpp)
target_link_libraries(og_draw PUBLIC og_core)

og_layer(geometry geo2d/*.cpp geo3d/*.cpp canvas/*.cpp curves/*.cpp freeform/*.cpp kinematics/*.cpp projective/*.cpp descriptive/*.cpp surfaces/*.cpp)
target_link_libraries(og_geometry PUBLIC og_draw)
# The spline batch kernels choose their instruction set with og_fractals' processor check.
target_link_libraries(og_geometry PRIVATE og_fractals)
# Cad3Data reads model files through assimp; relative paths fall back to the data folder.
target_link_libraries(og_geometry PRIVATE PkgConfig::ASSIMP)
# The curves on surfaces integrate with Boost.Odeint (header only, in param_surface_paths.cpp).
target_include_directories(og_geometry SYSTEM PRIVATE ${OG_BOOST_ODEINT_DIR})

# Solids (geometry layer): CGAL's corefinement stays private to this library, in two files.
og_layer(solids solids/*.cpp)
target_link_libraries(og_solids PUBLIC og_geometry PRIVATE CGAL::CGAL)

og_layer(render render/*.cpp)
target_link_libraries(og_render PUBLIC og_draw PRIVATE PkgConfig::EPOXY PkgConfig::EGL PkgConfig::CAIRO
  PkgConfig::FREETYPE PkgConfig::GLU PkgConfig::PNG)
target_compile_definitions(og_render PRIVATE OG_FONT_FILE="${OG_FONT_FILE}")
# zlib (which libpng needs anyway) compresses PDF content streams and the images of EPS files.
find_package(ZLIB REQUIRED)
target_link_libraries(og_render PRIVATE ZLIB::ZLIB)
target_compile_definitions(og_render PRIVATE OG_WITH_ZLIB)

og_layer(app app/*.cpp)
target_link_libraries(og_app PUBLIC og_geometry og_solids og_render og_fractals PRIVATE nlohmann_json::nlohmann_json CLI11::CLI11 ${CMAKE_DL_LIBS})
# The interactive window (viewer*.cpp): GLFW, Dear ImGui and its backends (copied into third_party).
# Without it (OG_WITH_WINDOW=OFF) viewer_unavailable.cpp says so when a window is asked for.
get_target_property(og_app_sources og_app SOURCES)
set(og_window_files "/(viewer|viewer_bars|viewer_canvas|viewer_dialogs|viewer_input|viewer_window)\\.cpp$|/third_party/")
if(OG_WITH_WINDOW)
  list(FILTER og_app_sources EXCLUDE REGEX "/viewer_unavailable\\.cpp$")
  target_link_libraries(og_app PRIVATE PkgConfig::GLFW PkgConfig::IMGUI PkgConfig::EPOXY)
  target_compile_definitions(og_app PRIVATE OG_FONT_FILE="${OG_FONT_FILE}")
  file(GLOB_RECURSE og_imgui_backends CONFIGURE_DEPENDS app/third_party/imgui_backends/*.cpp)
  set_source_files_properties(${og_imgui_backends} PROPERTIES COMPILE_OPTIONS -w)
else()
  list(FILTER og_app_sources EXCLUDE REGEX "${og_window_files}")
endif()
set_property(TARGET og_app PROPERTY SOURCES ${og_app_sources})

# opengeom::opengeom: every layer, as a user's program links it.
add_library(og_opengeom INTERFACE)
target_link_libraries(og_opengeom INTERFACE og_app)
set_target_properties(og_opengeom PROPERTIES EXPORT_NAME opengeom)
add_library(opengeom::opengeom ALIAS og_opengeom)
