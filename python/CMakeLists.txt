# The Python module `bde` (pybind11): bde/__init__.py (the Cloud class and the functions
# over clouds) and the compiled bde/_bde (everything else), laid out in the build tree as
# it is installed, so `PYTHONPATH=build/python python3 -c 'import bde'` works.
#
# Debian's interpreter, not the first python3 on PATH: numpy (python3-numpy) and pybind11
# are Debian packages, and a python3 from pyenv or a virtualenv has neither (PITFALLS).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the bde module is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)
message(STATUS "Python module bde for ${Python_EXECUTABLE} (${Python_VERSION})")

set(BDE_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
# NO_EXTRAS: no link-time optimisation (slow with GCC, and the work is in the libraries).
pybind11_add_module(bde_python MODULE NO_EXTRAS
  src/module.cpp
  src/cloud_binding.cpp
  src/normals_binding.cpp
  src/scene_binding.cpp
  src/tree_binding.cpp
)
target_include_directories(bde_python PRIVATE ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(bde_python PRIVATE bde::io bde::kdtree bde::normals bde::render
  OpenMP::OpenMP_CXX bde_warnings)
# GCC 12 warns of an uninitialised Eigen vector inside pybind11's own Eigen caster
# (pybind11/eigen/matrix.h, a false positive once inlined); nothing of ours.
target_compile_options(bde_python PRIVATE -Wno-maybe-uninitialized)
set_target_properties(bde_python PROPERTIES OUTPUT_NAME _bde
  LIBRARY_OUTPUT_DIRECTORY ${BDE_PYTHON_DIR}/bde
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
file(MAKE_DIRECTORY ${BDE_PYTHON_DIR}/bde)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/bde/__init__.py ${BDE_PYTHON_DIR}/bde/__init__.py
  SYMBOLIC)
set(BDE_PYTHON_DIR ${BDE_PYTHON_DIR} PARENT_SCOPE)
set(BDE_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)

if(BDE_SHARED_LIBS)
  # lib/python3.X/dist-packages: on Debian's Python's path for both /usr and /usr/local.
  set(BDE_PYTHON_INSTALL_DIR
    lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
    CACHE STRING "Where `cmake --install` puts the Python package bde, under the prefix")
  file(RELATIVE_PATH to_libraries /prefix/${BDE_PYTHON_INSTALL_DIR}/bde /prefix/${CMAKE_INSTALL_LIBDIR})
  set_target_properties(bde_python PROPERTIES INSTALL_RPATH "$ORIGIN/${to_libraries}")
  install(TARGETS bde_python LIBRARY DESTINATION ${BDE_PYTHON_INSTALL_DIR}/bde)
  install(FILES bde/__init__.py DESTINATION ${BDE_PYTHON_INSTALL_DIR}/bde)
endif()
