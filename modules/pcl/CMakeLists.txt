# The PCL bridge (header-only templates over PCL's point types): conversions between
# bde::PointCloud and pcl::PointCloud<PointT>, and bde::pcl::NormalEstimation, a drop-in
# for pcl::NormalEstimationOMP. PCL's headers live here and in modules/io only; a program
# using BDE::pcl includes and links PCL itself, as every PCL program does.
add_library(bde_pcl INTERFACE)
add_library(bde::pcl ALIAS bde_pcl)
target_include_directories(bde_pcl INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(bde_pcl INTERFACE bde::core bde::kdtree bde::normals)
