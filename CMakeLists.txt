# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.18)
# C as well as C++: Debian's VTK config (pulled in by PCL) links VTK::mpi, which needs
# MPI::MPI_C, found only with C enabled.
project(bde VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

include(GNUInstallDirs)

option(BDE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(BDE_BUILD_BENCH "Build bde-bench" ON)
option(BDE_BUILD_VIEW "Build the VTK viewer (modules/view, bde-view)" ON)
option(BDE_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(BDE_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; implies the sanitizers)" OFF)
option(BDE_BUILD_PYTHON "Build the Python module bde (pybind11, python/)" ON)
option(BDE_MAN_PAGES "Generate the tools' man pages from their --help (help2man)" ON)
# Shared libraries: what `cmake --install` puts under a prefix for other programs (and the
# Python module) to link, with PCL, tinyxml2, libpng and OpenMP hidden inside them.
option(BDE_SHARED_LIBS "Build the modules as shared libraries (needed for installing)" ON)
set(BUILD_SHARED_LIBS ${BDE_SHARED_LIBS})
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Installed tools find the installed libraries beside them, wherever the prefix is.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# The sanitizer build (.ci/run builds one beside the release build): -O1 keeps it fast to
# compile and the reports readable; any undefined behaviour stops the process, a float
# converted to an integer it does not fit included (which -fsanitize=undefined leaves out).
if(BDE_SANITIZE OR BDE_FUZZ)
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow
    -fno-sanitize-recover=undefined,float-cast-overflow -fno-omit-frame-pointer -O1 -g)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    # Not undefined behaviour, but a value changed without a word: an integer narrowed
    # to a type that cannot hold it, or a negative made unsigned, where no cast says so.
    add_compile_options(-fsanitize=implicit-conversion -fno-sanitize-recover=implicit-conversion
      -fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/cmake/sanitizer_ignore.txt)
    add_link_options(-fsanitize=implicit-conversion)
  endif()
endif()
if(BDE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BDE_FUZZ needs clang: CC=clang CXX=clang++ cmake -DBDE_FUZZ=ON ...")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenEXR 3 CONFIG REQUIRED)  # .exr images with the render's passes (modules/io)
# PCL: io inside modules/io; kdtree (and FLANN through it), search, features and
# segmentation only in the cross-check tests, bde-normals' comparison and bde-bench.
find_package(PCL 1.10 REQUIRED COMPONENTS common io kdtree search features segmentation)

# Warning flags for our own targets only; linked PRIVATE so they never leak.
add_library(bde_warnings INTERFACE)
target_compile_options(bde_warnings INTERFACE -Wall -Wextra)

configure_file(cmake/version.h.in ${CMAKE_BINARY_DIR}/generated/bde/version.h @ONLY)

add_subdirectory(modules/core)
add_subdirectory(modules/io)
add_subdirectory(modules/geometry)
add_subdirectory(modules/kdtree)
add_subdirectory(modules/normals)
add_subdirectory(modules/render)
add_subdirectory(modules/pcl)
if(BDE_BUILD_VIEW)
  set(BDE_VTK_LIBRARIES VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore
    VTK::RenderingOpenGL2 VTK::RenderingAnnotation VTK::RenderingFreeType
    VTK::InteractionStyle VTK::RenderingUI)
  find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel RenderingCore
    RenderingOpenGL2 RenderingAnnotation RenderingFreeType InteractionStyle RenderingUI)
  find_package(X11 REQUIRED)
  add_subdirectory(modules/view)
endif()
if(BDE_BUILD_BENCH)
  find_package(nanoflann REQUIRED)
  find_package(embree 3 QUIET)
  message(STATUS "Embree 3 for bde-bench rays: ${embree_FOUND}")
endif()
add_subdirectory(tools)
if(BDE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(BDE_SHARED_LIBS)
  include(cmake/install.cmake)
else()
  message(STATUS "BDE_SHARED_LIBS is OFF: no install rules (install needs the shared libraries)")
endif()
if(BDE_FUZZ)
  add_subdirectory(fuzz)
endif()

# The Blender add-on (blender/bde_blender, Python) loadable from the build tree:
# BLENDER_USER_SCRIPTS=build/blender_scripts blender --addons bde_blender
set(BDE_BLENDER_SCRIPTS ${CMAKE_BINARY_DIR}/blender_scripts)
file(MAKE_DIRECTORY ${BDE_BLENDER_SCRIPTS}/addons)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/blender/bde_blender
  ${BDE_BLENDER_SCRIPTS}/addons/bde_blender SYMBOLIC)

if(BDE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
