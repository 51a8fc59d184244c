// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Spatial tiles of a cloud, each an independent job's input (bde-tile split), and the
// cores written back as one cloud in the original point order (bde-tile merge).
//
// A tile is the points of one square column of the cloud's x y extent (its core) and, for
// the neighbourhoods of the stage that follows, every point within `halo` of that square
// (its halo), all in their original order. A stage that computes each point from the
// points within `halo` of it (k-NN neighbourhoods when the halo covers the core points'
// k-th nearest, radius neighbourhoods when it is the radius) then gives each core point
// what it gives on the whole cloud, bit for bit: the neighbours are the same points in the
// same order, because the k-NN ranks ties by index (kdtree/point_tree.h).
//
// DIR/tiles.txt indexes the tiles; beside each tile file, FILE.idx holds the original
// index of each of its points (u64 little-endian, bit 63 set for halo points) after the
// 8 bytes "BDETIDX1" and the u64 count.

#include <cstddef>
#include <string>
#include <vector>

#include "bde/core/point_cloud.h"
#include "bde/io/cloud_io.h"

namespace bde::tool {

struct SplitOptions {
    double size = 0;  ///< the tiles' side, in cloud units
    /// How far beyond its square every tile takes points, unless `reach` is given.
    double halo = 0;
    /// How far each point's neighbourhood reaches (empty: `halo` for every tile): a tile's
    /// halo is then the farthest reach of its core points.
    std::vector<float> reach;
    io::Format format = io::Format::Bde;  ///< the tiles' files (BDE: exact, every field)
    std::string source;                   ///< the input's name, recorded in the index
};

struct SplitReport {
    std::size_t tiles = 0, points = 0, haloPoints = 0;
    double widestHalo = 0;
};

/// Writes the tiles of `cloud` (valid points only: drop the others first) into `dir`
/// (created if missing) and their index, last. UsageError for a size that is not positive
/// and finite or a halo that is negative.
SplitReport splitCloud(const PointCloud& cloud, const std::string& dir,
                       const SplitOptions& options);

/// How far each point's k-NN neighbourhood of k points reaches: the distance to its k-th
/// nearest (the point included), a little enlarged. OpenMP over the points.
std::vector<float> knnReach(const PointCloud& cloud, std::size_t k);

/// The cores of the tiles that `dir`'s index names, read from their files (as the stage
/// left them) in the original point order. InputError naming the file for a tile that
/// lost or gained points, an index that does not parse, tiles of differing fields.
PointCloud mergeTiles(const std::string& dir);

}  // namespace bde::tool
