// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// numpy arrays in and out of BDE's flat arrays. Out: a std::vector moved into a capsule
// that the array keeps alive, so results reach Python without a copy. In: C-contiguous
// arrays of the right type are read in place; anything else (float64 points, a strided
// slice) is converted once by pybind11's forcecast, as numpy's own functions do.

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace bde::python {

namespace py = pybind11;

template <class T>
using InArray = py::array_t<T, py::array::c_style | py::array::forcecast>;

/// A numpy array of `shape` over the vector's elements, owning them (no copy).
template <class T>
py::array_t<T> adopt(std::vector<T>&& values, std::vector<py::ssize_t> shape) {
    if (values.empty()) return py::array_t<T>(shape);  // no buffer to own
    auto* owner = new std::vector<T>(std::move(values));
    py::capsule base(owner, [](void* p) { delete static_cast<std::vector<T>*>(p); });
    return py::array_t<T>(std::move(shape), owner->data(), base);
}

/// The same for one value per point: shape (n,).
template <class T>
py::array_t<T> adoptColumn(std::vector<T>&& values) {
    const auto n = static_cast<py::ssize_t>(values.size());
    return adopt(std::move(values), {n});
}

/// The same for three values per point: shape (n, 3).
template <class T>
py::array_t<T> adoptRows3(std::vector<T>&& values) {
    const auto n = static_cast<py::ssize_t>(values.size() / 3);
    return adopt(std::move(values), {n, py::ssize_t(3)});
}

inline std::string shapeText(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
    return s + (a.ndim() == 1 ? ",)" : ")");
}

/// Number of rows of an (N, 3) array; a single point (3,) counts as one row when
/// `allowSingle`. Throws ValueError naming `what` otherwise.
inline std::size_t rowsOf3(const py::array& a, const char* what, bool allowSingle = false) {
    if (a.ndim() == 2 && a.shape(1) == 3) return std::size_t(a.shape(0));
    if (allowSingle && a.ndim() == 1 && a.shape(0) == 3) return 1;
    throw py::value_error(std::string(what) + ": expected an (N, 3) array" +
                          (allowSingle ? " or one point (3,)" : "") + ", got shape " +
                          shapeText(a));
}

/// Checks that a per-point array has `n` rows of `columns` values (columns 1: shape (n,)).
inline void checkPerPoint(const py::array& a, std::size_t n, int columns, const std::string& what) {
    const bool ok = columns == 1
                        ? a.ndim() == 1 && std::size_t(a.shape(0)) == n
                        : a.ndim() == 2 && std::size_t(a.shape(0)) == n && a.shape(1) == columns;
    if (ok) return;
    const std::string expected =
        columns == 1 ? "(" + std::to_string(n) + ",)"
                     : "(" + std::to_string(n) + ", " + std::to_string(columns) + ")";
    throw py::value_error(what + ": expected shape " + expected + " (one per point), got " +
                          shapeText(a));
}

/// A copy of an array's elements as a vector (for the C++ cloud, which owns its arrays).
template <class T>
std::vector<T> toVector(const InArray<T>& a) {
    return std::vector<T>(a.data(), a.data() + a.size());
}

}  // namespace bde::python
