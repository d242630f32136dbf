cmake_minimum_required(VERSION 3.25)
project(opengeom VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # user scenes are loaded as shared objects
# A project that includes opengeom with add_subdirectory chooses its own build type and
# gets neither the tests nor the benchmarks unless it asks.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OG_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(OG_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(OG_WITH_WINDOW "Build the interactive window (GLFW, Dear ImGui)" ON)
option(OG_FUZZ "Build the libraries, og and the fuzz harnesses of tests/fuzz only (clang, ASan + UBSan)" OFF)
option(OG_INSTALL "Install og, the libraries, headers and data with cmake --install" ${PROJECT_IS_TOP_LEVEL})

include(GNUInstallDirs)

include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)

add_subdirectory(src)
add_subdirectory(examples)
add_subdirectory(tools)
if(OG_FUZZ)
  # The harnesses, and og itself with the same instrumentation: scripts/sanitize-scenes can render
  # the gallery with it, so one sanitizer build serves both short runs of scripts/test.
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()
include(cmake/OpengeomScene.cmake)
if(OG_INSTALL)
  include(cmake/Install.cmake)
endif()
if(OG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(OG_BUILD_BENCH)
  add_subdirectory(bench)
endif()
