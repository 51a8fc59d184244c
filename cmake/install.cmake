# SPDX-License-Identifier: BSD-3-Clause
# What `cmake --install` puts under the prefix: the tools (and their man pages, from
# tools/CMakeLists.txt), the public headers of core, io, geometry, kdtree, normals, render and the
# PCL bridge, the shared libraries, a CMake package (find_package(BDE), targets
# BDE::<module>; BDE::pcl is header-only) and a pkg-config file. Private headers (modules/*/src) and the viewer's module are not
# installed. tests/install checks the result by building examples/ against it.
include(CMakePackageConfigHelpers)

set(BDE_INSTALLED_MODULES core io geometry kdtree normals render)
foreach(m ${BDE_INSTALLED_MODULES})
  set_target_properties(bde_${m} PROPERTIES EXPORT_NAME ${m}
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  install(TARGETS bde_${m} EXPORT BDETargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/modules/${m}/include/bde
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
endforeach()
# The PCL bridge: templates only; its users include and link PCL as PCL programs do.
set_target_properties(bde_pcl PROPERTIES EXPORT_NAME pcl)
install(TARGETS bde_pcl EXPORT BDETargets)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/modules/pcl/include/bde DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_BINARY_DIR}/generated/bde/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bde)

set(BDE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/BDE)
install(EXPORT BDETargets NAMESPACE BDE:: DESTINATION ${BDE_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/BDEConfig.cmake.in
  ${CMAKE_BINARY_DIR}/BDEConfig.cmake INSTALL_DESTINATION ${BDE_CMAKE_DIR})
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/BDEConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/BDEConfig.cmake ${CMAKE_BINARY_DIR}/BDEConfigVersion.cmake
  DESTINATION ${BDE_CMAKE_DIR})

configure_file(${PROJECT_SOURCE_DIR}/cmake/bde.pc.in ${CMAKE_BINARY_DIR}/bde.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/bde.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
