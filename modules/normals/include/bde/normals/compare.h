// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Comparison statistics of two sets of normals: the angle between them ignoring sign
// (estimated normals have none), and how often the signs disagree.

#include <cstddef>

namespace bde::normals {

struct AngleStatistics {
    std::size_t compared = 0;  ///< pairs where both normals are finite
    double meanDegrees = 0, medianDegrees = 0, p95Degrees = 0, maxDegrees = 0;
    double signDisagreement = 0;  ///< share of compared pairs with a . b < 0
};

/// Compares normals a[i] and b[i] for i < n (3n floats each).
AngleStatistics compareNormals(const float* a, const float* b, std::size_t n);

}  // namespace bde::normals
