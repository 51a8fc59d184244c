# The VTK quick look. VTK (and Xlib) stay inside this module's .cpp files and bde-view.
# Static: linked into bde-view and bde-bench only, never installed as a library.
add_library(bde_view STATIC
  src/coloring.cpp
  src/display.cpp
  src/viewer.cpp
  src/visibility.cpp
  src/vtk_scene.cpp
)
add_library(bde::view ALIAS bde_view)
target_include_directories(bde_view PUBLIC include)
target_link_libraries(bde_view PUBLIC bde::core PRIVATE bde::io bde::kdtree bde::render ${BDE_VTK_LIBRARIES}
  X11::X11 OpenMP::OpenMP_CXX bde_warnings)
# VTK's object factories (OpenGL render window, FreeType text) register through autoinit.
vtk_module_autoinit(TARGETS bde_view MODULES ${BDE_VTK_LIBRARIES})
