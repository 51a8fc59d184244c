add_library(bde_render
  src/camera.cpp
  src/denoise.cpp
  src/diagnostics.cpp
  src/render_scene.cpp
  src/renderer.cpp
)
add_library(bde::render ALIAS bde_render)
# internal/: the bench's hook (ray_queries.h), seen in the build, never installed.
target_include_directories(bde_render PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/internal> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(bde_render PUBLIC bde::core bde::geometry bde::kdtree PRIVATE bde::normals OpenMP::OpenMP_CXX bde_warnings)
