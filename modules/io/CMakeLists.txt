add_library(bde_io
  src/bde_ascii.cpp
  src/cloud_io.cpp
  src/cloud_stream.cpp
  src/colour_depth.cpp
  src/column_binding.cpp
  src/column_rows.cpp
  src/output_columns.cpp
  src/row_decoding.cpp
  src/exr.cpp
  src/exr_header_check.cpp
  src/atomic_output.cpp
  src/file_util.cpp
  src/image_io.cpp
  src/las_read.cpp
  src/las_write.cpp
  src/pcd.cpp
  src/ply.cpp
  src/scene_clouds.cpp
  src/scene_xml.cpp
  src/xyz.cpp
)
add_library(bde::io ALIAS bde_io)
target_include_directories(bde_io PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# PCL stays PRIVATE: no public io header includes it.
target_include_directories(bde_io SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(bde_io PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(bde_io PUBLIC bde::core PRIVATE pcl_io pcl_common tinyxml2::tinyxml2 PNG::PNG OpenEXR::OpenEXR bde_warnings)
