// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Synthetic clouds the benchmarks share, seeded so that every run measures the same data.

#include <cstddef>

#include "bde/core/point_cloud.h"

namespace bde::bench {

/// A scanner-like cloud: the height field z = 0.1 sin(3x) cos(2y) with its normals at
/// seeded random (x, y) in [-1, 1]^2, in random order (as a shuffled scan).
PointCloud wavySurface(std::size_t n);

}  // namespace bde::bench
