# Shared by every tool: the outer try/catch, exit codes and message format.
add_library(bde_tool_common INTERFACE)
target_include_directories(bde_tool_common INTERFACE common)
target_link_libraries(bde_tool_common INTERFACE CLI11::CLI11 bde::io)

add_executable(bde-convert bde-convert/main.cpp)
target_link_libraries(bde-convert PRIVATE bde::io bde_tool_common bde_warnings)

add_executable(bde-info bde-info/main.cpp)
target_link_libraries(bde-info PRIVATE bde::io bde::kdtree bde::render bde_tool_common bde_warnings)

add_executable(bde-kdbuild bde-kdbuild/main.cpp)
target_link_libraries(bde-kdbuild PRIVATE bde::io bde::kdtree bde::render bde_tool_common bde_warnings)

# bde-normals links PCL's features and FLANN for --compare-pcl and --backend flann; they
# stay in pcl_peer.cpp.
add_executable(bde-normals bde-normals/main.cpp bde-normals/pcl_peer.cpp bde-normals/report.cpp)
target_include_directories(bde-normals SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(bde-normals PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(bde-normals PRIVATE bde::io bde::kdtree bde::normals bde_tool_common bde_warnings
  pcl_features pcl_search pcl_kdtree pcl_common FLANN::FLANN lz4 OpenMP::OpenMP_CXX)

add_executable(bde-render bde-render/main.cpp bde-render/init_scene.cpp)
target_link_libraries(bde-render PRIVATE bde::io bde::kdtree bde::render bde_tool_common bde_warnings)

if(BDE_BUILD_BENCH)
  add_executable(bde-bench
    bde-bench/main.cpp
    bde-bench/bench_clouds.cpp
    bde-bench/convert_bench.cpp
    bde-bench/embree_discs.cpp
    bde-bench/knn_bench.cpp
    bde-bench/normals_bench.cpp
    bde-bench/rays_bench.cpp
    bde-bench/render_bench.cpp
    bde-bench/view_bench.cpp
  )
  # The peers (PCL's kdtree, FLANN, nanoflann) are linked here and in the cross-checks only.
  target_include_directories(bde-bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(bde-bench PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(bde-bench PRIVATE bde::io bde::kdtree bde::normals bde::render bde::view bde_tool_common bde_warnings
    pcl_features pcl_search pcl_kdtree pcl_common FLANN::FLANN lz4 nanoflann::nanoflann OpenMP::OpenMP_CXX
    X11::X11)
  # Embree is the state of the art the ray cases compare against; optional.
  if(embree_FOUND)
    target_compile_definitions(bde-bench PRIVATE BDE_HAVE_EMBREE)
    target_link_libraries(bde-bench PRIVATE embree)
  endif()
  target_compile_definitions(bde-bench PRIVATE
    BDE_TOOLS_DIR="${CMAKE_BINARY_DIR}/tools" BDE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()

if(BDE_BUILD_VIEW)
  add_executable(bde-view bde-view/main.cpp)
  target_link_libraries(bde-view PRIVATE bde::io bde::normals bde::render bde::view bde_tool_common bde_warnings)
endif()
