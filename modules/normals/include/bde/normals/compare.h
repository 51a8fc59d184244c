// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Comparison of two sets of normals: reference normals matched to a cloud's points by
// position, the angle between two normals ignoring sign (estimated normals have none), and
// statistics over all pairs. bde-normals --compare and bde-view --color-by error share
// these, so that the numbers one prints are the colours the other shows.

#include <cstddef>
#include <vector>

namespace bde::normals {

struct AngleStatistics {
    std::size_t compared = 0;  ///< pairs where both normals are finite
    double meanDegrees = 0, medianDegrees = 0, p95Degrees = 0, maxDegrees = 0;
    double signDisagreement = 0;  ///< share of compared pairs with a . b < 0
};

/// The angle in degrees, in [0, 90], between the lines of normals a and b (3 floats each,
/// any length); NaN when either is zero or not finite.
double angleDegrees(const float* a, const float* b);

/// angleDegrees(a + 3i, b + 3i) for i < n, as floats.
std::vector<float> anglesDegrees(const float* a, const float* b, std::size_t n);

/// Compares normals a[i] and b[i] for i < n (3n floats each).
AngleStatistics compareNormals(const float* a, const float* b, std::size_t n);

/// Reference normals for each of n points (3n floats): those of the reference point within
/// `tolerance` of it (nearest first), NaN where none is. `matched` counts the matched.
std::vector<float> matchNormalsByPosition(const float* positions, std::size_t n,
                                          const float* refPositions, const float* refNormals,
                                          std::size_t refCount, float tolerance,
                                          std::size_t& matched);

}  // namespace bde::normals
