# opengeom_add_scene( TARGET FILE [NAME name] [SECTION section] [FRAMES n] [3D] [DESCRIPTION text] ): builds a
# handbook-style scene file into its own program — the og command line with this one scene
# (`TARGET` opens the window, `TARGET render --out x.png` renders it; cmake/scene_main.cpp).
# The scene is wrapped as the gallery's scenes are (scene_wrapper.cpp.in); NAME defaults to the
# target, FRAMES (the frames a video shows) to 1. Given by find_package( opengeom ) and, for a
# project that adds opengeom as a subdirectory, by opengeom's own CMakeLists.txt.
function(opengeom_add_scene target file)
  cmake_parse_arguments(PARSE_ARGV 2 arg "3D" "NAME;SECTION;FRAMES;DESCRIPTION" "")
  get_property(prefix GLOBAL PROPERTY OPENGEOM_PREFIX)
  if(prefix)  # an installed opengeom (opengeom-config.cmake)
    set(share ${prefix}/share/opengeom)
  else()      # the source tree this file is in
    set(share ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  endif()
  get_filename_component(SCENE_FILE "${file}" ABSOLUTE)
  if(NOT EXISTS "${SCENE_FILE}")
    message(FATAL_ERROR "opengeom_add_scene(${target}): ${SCENE_FILE} does not exist")
  endif()
  set(SCENE_NAME ${target})
  if(arg_NAME)
    set(SCENE_NAME ${arg_NAME})
  endif()
  string(MAKE_C_IDENTIFIER "user_${SCENE_NAME}" SCENE_ID)
  set(SCENE_MODULE user)
  set(SCENE_SECTION "${arg_SECTION}")
  string(REPLACE "\"" "\\\"" SCENE_DESCRIPTION "${arg_DESCRIPTION}")
  set(SCENE_FRAMES 1)
  if(arg_FRAMES)
    set(SCENE_FRAMES ${arg_FRAMES})
  endif()
  set(SCENE_IS3D false)
  if(arg_3D)
    set(SCENE_IS3D true)
  endif()
  set(wrapper ${CMAKE_CURRENT_BINARY_DIR}/${target}_scene.cpp)
  configure_file(${share}/scene_wrapper.cpp.in ${wrapper} @ONLY)
  set_source_files_properties(${wrapper} PROPERTIES OBJECT_DEPENDS ${SCENE_FILE})
  add_executable(${target} ${wrapper} ${share}/scene_main.cpp)
  target_link_libraries(${target} PRIVATE opengeom::opengeom)
  target_compile_features(${target} PRIVATE cxx_std_20)
  get_filename_component(scene_folder "${SCENE_FILE}" DIRECTORY)
  target_include_directories(${target} PRIVATE ${scene_folder})  # the scene's own headers
  target_compile_definitions(${target} PRIVATE OG_SCENE_NAME="${SCENE_NAME}" OG_PREFIX="${prefix}")
endfunction()
