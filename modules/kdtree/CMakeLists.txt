add_library(bde_kdtree
  src/point_tree.cpp
  src/leaf_records.cpp
  src/surfel_bvh.cpp
  src/surfel_radius.cpp
  src/surfel_tree.cpp
  src/tree_file.cpp
)
add_library(bde::kdtree ALIAS bde_kdtree)
target_include_directories(bde_kdtree PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(bde_kdtree PUBLIC bde::core PRIVATE OpenMP::OpenMP_CXX bde_warnings)
