# One library a layer; a layer links only the layers above it (docs/ARCHITECTURE.md).
function(og_layer name)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${ARGN})
  add_library(og_${name} STATIC ${sources})
  add_library(og::${name} ALIAS og_${name})
  target_include_directories(og_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(og_${name} PRIVATE og_options)
endfunction()

og_layer(core core/*.cpp)
target_link_libraries(og_core PRIVATE Eigen3::Eigen)

include(${CMAKE_CURRENT_SOURCE_DIR}/fractals.cmake)

og_layer(draw draw/*.cpp)
target_link_libraries(og_draw PUBLIC og_core)

og_layer(geometry geo2d/*.cpp geo3d/*.cpp canvas/*.cpp curves/*.cpp freeform/*.cpp kinematics/*.cpp projective/*.cpp descriptive/*.cpp surfaces/*.cpp)
target_link_libraries(og_geometry PUBLIC og_draw)
# The spline batch kernels choose their instruction set with og_fractals' processor check.
target_link_libraries(og_geometry PRIVATE og_fractals)
# Cad3Data reads model files through assimp; relative paths fall back to examples/data.
target_link_libraries(og_geometry PRIVATE PkgConfig::ASSIMP)
# Paths of the tree go only to the files that use them, so the other objects do not depend on
# where the tree is (ccache shares them between checkouts).
set_source_files_properties(geo3d/cad3_data.cpp PROPERTIES
  COMPILE_DEFINITIONS OG_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/data")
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
target_link_libraries(og_app PRIVATE PkgConfig::GLFW PkgConfig::IMGUI PkgConfig::EPOXY)
target_compile_definitions(og_app PRIVATE OG_FONT_FILE="${OG_FONT_FILE}")
file(GLOB_RECURSE og_imgui_backends CONFIGURE_DEPENDS app/third_party/imgui_backends/*.cpp)
set_source_files_properties(${og_imgui_backends} PROPERTIES COMPILE_OPTIONS -w)
set_source_files_properties(app/scene_loader.cpp app/texture_map_file.cpp PROPERTIES COMPILE_DEFINITIONS
  "OG_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";OG_BINARY_DIR=\"${PROJECT_BINARY_DIR}\";OG_CXX_COMPILER=\"${CMAKE_CXX_COMPILER}\"")
