add_library(bde_geometry
  src/surfels.cpp
)
add_library(bde::geometry ALIAS bde_geometry)
target_include_directories(bde_geometry PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(bde_geometry PUBLIC bde::core PRIVATE bde_warnings)
