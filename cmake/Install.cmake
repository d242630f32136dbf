# cmake --install: og, the libraries of the layers, the public headers, the scene wrapper, the
# gallery's scene files and data, the CMake package (find_package( opengeom )), the man page and
# the bash completion; cpack: a Debian package of all that.
#   PREFIX/bin/og
#   PREFIX/include/opengeom/            opengeom.h, og/…   (user scenes: -I PREFIX/include/opengeom)
#   PREFIX/lib…/libog_<layer>.a, PREFIX/lib…/cmake/opengeom/
#   PREFIX/share/opengeom/              scene_wrapper.cpp.in, scene_main.cpp, examples/ (with data/)
# Installation (og/core/installation.h) finds PREFIX/share/opengeom from PREFIX/bin/og.
include(CMakePackageConfigHelpers)
set(og_share ${CMAKE_INSTALL_DATADIR}/opengeom)
set(og_cmake ${CMAKE_INSTALL_LIBDIR}/cmake/opengeom)

install(TARGETS og RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS og_core og_draw og_fractals og_geometry og_solids og_render og_app og_opengeom og_options
  EXPORT opengeom-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
set_target_properties(og_options PROPERTIES EXPORT_NAME options)
install(EXPORT opengeom-targets NAMESPACE opengeom:: DESTINATION ${og_cmake})

install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/opengeom)
install(FILES cmake/scene_wrapper.cpp.in cmake/scene_main.cpp DESTINATION ${og_share})
# Every folder of scenes with the headers they include, and the models and pictures of data/.
install(DIRECTORY examples/ DESTINATION ${og_share}/examples FILES_MATCHING PATTERN "*.cpp" PATTERN "*.h"
  PATTERN "*.obj" PATTERN "*.stl" PATTERN "*.ply" PATTERN "*.off" PATTERN "*.png")

set(OG_WINDOW_MODULES "")
if(OG_WITH_WINDOW)
  set(OG_WINDOW_MODULES "\"GLFW;glfw3\" \"IMGUI;imgui\"")
endif()
configure_package_config_file(cmake/opengeom-config.cmake.in ${PROJECT_BINARY_DIR}/opengeom-config.cmake
  INSTALL_DESTINATION ${og_cmake})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/opengeom-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/opengeom-config.cmake ${PROJECT_BINARY_DIR}/opengeom-config-version.cmake
  cmake/OpengeomScene.cmake DESTINATION ${og_cmake})

install(FILES docs/og.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(FILES scripts/og-completion.bash RENAME og DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)

# The Debian package: og's shared libraries found by dpkg-shlibdeps, and what building a scene
# needs (the compiler, the development packages the static libraries link, the font).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME opengeom)
set(CPACK_PACKAGE_CONTACT "opengeom <opengeom@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "geometric programming after the handbook Open Geometry GL 2.0")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "g++, pkg-config, fonts-dejavu-core, libgl1-mesa-dri, libegl1, \
libepoxy-dev, libegl-dev, libglu1-mesa-dev, libcairo2-dev, libfreetype-dev, libpng-dev, zlib1g-dev, \
libassimp-dev, libcgal-dev, libgmp-dev, libmpfr-dev, libboost-dev, libglfw3-dev, libimgui-dev, libeigen3-dev, libcli11-dev, nlohmann-json3-dev")
# clang: scene files compile with it when it is there, in about half gcc's time (live reload).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "cmake, ffmpeg, libjs-three, clang")
include(CPack)
