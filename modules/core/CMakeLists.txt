add_library(bde_core
  src/error.cpp
  src/object.cpp
  src/point_cloud.cpp
)
add_library(bde::core ALIAS bde_core)
target_include_directories(bde_core PUBLIC include ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(bde_core PUBLIC Eigen3::Eigen PRIVATE bde_warnings)
