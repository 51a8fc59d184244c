// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The parts of the Python module bde._bde, one function per part (module.cpp calls them).

#include <pybind11/pybind11.h>

#include "bde/core/point_cloud.h"

namespace bde::python {

namespace py = pybind11;

void bindClouds(py::module_& m);   ///< reading and writing clouds (cloud_binding.cpp)
void bindScene(py::module_& m);    ///< transforms, materials, scenes, rendering (scene_binding.cpp)
void bindNormals(py::module_& m);  ///< normal estimation and orientation (normals_binding.cpp)
void bindTrees(py::module_& m);    ///< the point tree and the surfel tree (tree_binding.cpp)

/// A bde::PointCloud copied from a Python bde.Cloud's arrays; ValueError naming the
/// attribute for a wrong shape or length.
PointCloud cloudFromPython(const py::handle& cloud);

}  // namespace bde::python
