add_library(bde_core
  src/error.cpp
  src/huge_pages.cpp
  src/image.cpp
  src/object.cpp
  src/sensor.cpp
  src/point_cloud.cpp
  src/scene.cpp
  src/threads.cpp
)
add_library(bde::core ALIAS bde_core)
# include/ is the installed API; internal/ holds helpers the other modules and the tools
# share in the build (timing, huge pages, checksums), never installed.
target_include_directories(bde_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/internal>
  $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(bde_core PUBLIC Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX bde_warnings)
