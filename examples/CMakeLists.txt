# SPDX-License-Identifier: BSD-3-Clause
# Short programs that use an installed BDE, built on their own:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/where/bde/is/installed
#   cmake --build build-examples
# docs/library.md walks through them; tests/install builds and runs them against a fresh
# install.
cmake_minimum_required(VERSION 3.18)
# C as well: Debian's VTK config, which PCL's pulls in (pcl_normals), links VTK::mpi, and
# that needs MPI::MPI_C, found only with C enabled.
project(bde_examples LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(BDE 0.1 REQUIRED)

add_executable(read_cloud read_cloud.cpp)
target_link_libraries(read_cloud PRIVATE BDE::io)

add_executable(estimate_normals estimate_normals.cpp)
target_link_libraries(estimate_normals PRIVATE BDE::io BDE::kdtree BDE::normals)

add_executable(query_tree query_tree.cpp)
target_link_libraries(query_tree PRIVATE BDE::io BDE::kdtree)

add_executable(render_scene render_scene.cpp)
target_link_libraries(render_scene PRIVATE BDE::io BDE::render)

# A PCL program switching to BDE's normals: it finds and links PCL itself, as before.
find_package(PCL 1.10 REQUIRED COMPONENTS common io features search kdtree)
add_executable(pcl_normals pcl_normals.cpp)
target_include_directories(pcl_normals SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(pcl_normals PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(pcl_normals PRIVATE BDE::pcl pcl_common pcl_io pcl_features pcl_search
  pcl_kdtree)
