# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets, one per parser BDE owns (clang, -DBDE_FUZZ=ON; scripts/fuzz.sh runs
# them). Each links the module with the sanitizers the top-level CMakeLists.txt turns on.
set(BDE_FUZZ_TARGETS bde pcd ply xyz las stream scene_xml light_file surfel_tree surfel_bvh
  point_tree pfm exr_part)
foreach(t ${BDE_FUZZ_TARGETS})
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE bde::io bde::kdtree bde_warnings)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
# --merge's part checks are bde-render's own code.
target_sources(fuzz_exr_part PRIVATE ${PROJECT_SOURCE_DIR}/tools/bde-render/parts.cpp)
target_include_directories(fuzz_exr_part PRIVATE ${PROJECT_SOURCE_DIR}/tools/bde-render)
target_link_libraries(fuzz_exr_part PRIVATE bde::render)
