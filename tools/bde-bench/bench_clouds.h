// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Synthetic clouds the benchmarks share, seeded so that every run measures the same data.

#include <cstddef>
#include <string>
#include <vector>

#include "bde/core/point_cloud.h"

namespace bde::bench {

/// A scanner-like cloud: the height field z = 0.1 sin(3x) cos(2y) with its normals at
/// seeded random (x, y) in [-1, 1]^2, in random order (as a shuffled scan).
PointCloud wavySurface(std::size_t n);

/// A real scan as the scanner wrote it, enlarged: copies of the valid points of `path` side
/// by side on a square grid (1.05 times the scan's extent apart, so that no copy touches
/// another), each copy in the file's own order, until there are at least `minPoints`.
/// Neighbouring points of the file are neighbours in space, as in every scanner's output.
PointCloud tiledScan(const std::string& path, std::size_t minPoints);

/// A benchmark's cloud by name: "random" (wavySurface of n points), "scan_bunny"
/// (bun_zipper.ply) or "scan_table" (table_scene_mug_stereo_textured.pcd, an organized
/// stereo scan) from dataDir, tiled to at least n points.
PointCloud benchCloud(const std::string& name, std::size_t n, const std::string& dataDir);

/// The names benchCloud knows.
const std::vector<std::string>& benchCloudNames();

}  // namespace bde::bench
