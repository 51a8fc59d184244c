add_library(bde_kdtree
  src/point_tree.cpp
  src/neighbour_distances.cpp
  src/leaf_records.cpp
  src/surfel_bvh_build.cpp
  src/surfel_bvh_trace.cpp
  src/surfel_radius.cpp
  src/surfel_tree.cpp
  src/tree_file.cpp
)
add_library(bde::kdtree ALIAS bde_kdtree)
target_include_directories(bde_kdtree PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(bde_kdtree PUBLIC bde::core bde::geometry PRIVATE OpenMP::OpenMP_CXX bde_warnings)

# The point tree's k best in SSE4.2 and in AVX2 registers: one file for each, compiled for
# that instruction set and run only where the processor has it (point_tree.cpp asks at run
# time); elsewhere the scalar kernel. Each is its own object library so that a test can
# check it shares no symbol with the baseline code.
include(CheckCXXCompilerFlag)
function(bde_kdtree_isa_kernel isa flag)
  string(MAKE_C_IDENTIFIER "BDE_COMPILER_HAS${flag}" has_flag)
  check_cxx_compiler_flag(${flag} ${has_flag})
  if(NOT ${has_flag} OR NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    return()
  endif()
  add_library(bde_kdtree_${isa} OBJECT src/point_tree_knn_${isa}.cpp)
  target_compile_options(bde_kdtree_${isa} PRIVATE ${flag})
  target_include_directories(bde_kdtree_${isa} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(bde_kdtree_${isa} PRIVATE bde::core bde::geometry bde_warnings)
  target_sources(bde_kdtree PRIVATE $<TARGET_OBJECTS:bde_kdtree_${isa}>)
  string(TOUPPER ${isa} upper)
  target_compile_definitions(bde_kdtree PRIVATE BDE_HAVE_${upper}_KERNEL)
endfunction()
bde_kdtree_isa_kernel(sse42 -msse4.2)
bde_kdtree_isa_kernel(avx2 -mavx2)
