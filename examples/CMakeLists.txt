# SPDX-License-Identifier: BSD-3-Clause
# Short programs that use an installed BDE, built on their own:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/where/bde/is/installed
#   cmake --build build-examples
# docs/library.md walks through them; tests/install builds and runs them against a fresh
# install.
cmake_minimum_required(VERSION 3.18)
project(bde_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(BDE 0.1 REQUIRED)

add_executable(read_cloud read_cloud.cpp)
target_link_libraries(read_cloud PRIVATE BDE::io)

add_executable(estimate_normals estimate_normals.cpp)
target_link_libraries(estimate_normals PRIVATE BDE::io BDE::normals)

add_executable(query_tree query_tree.cpp)
target_link_libraries(query_tree PRIVATE BDE::io BDE::kdtree)

add_executable(render_scene render_scene.cpp)
target_link_libraries(render_scene PRIVATE BDE::io BDE::render)
