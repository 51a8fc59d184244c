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

# The point tree's k best in AVX2 registers: one file compiled for AVX2, run only where the
# processor has it (point_tree.cpp asks at run time); elsewhere the scalar kernel. Its own
# object library so that a test can check it shares no symbol with the baseline code.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 BDE_COMPILER_HAS_MAVX2)
if(BDE_COMPILER_HAS_MAVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  add_library(bde_kdtree_avx2 OBJECT src/point_tree_knn_avx2.cpp)
  target_compile_options(bde_kdtree_avx2 PRIVATE -mavx2)
  target_include_directories(bde_kdtree_avx2 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(bde_kdtree_avx2 PRIVATE bde::core bde_warnings)
  target_sources(bde_kdtree PRIVATE $<TARGET_OBJECTS:bde_kdtree_avx2>)
  target_compile_definitions(bde_kdtree PRIVATE BDE_HAVE_AVX2_KERNEL)
endif()
