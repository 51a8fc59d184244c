// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The SAH tree as a versioned binary file (what bde-kdbuild writes and bde-render loads):
// a header (magic, version, node size, counts, bounds, build parameters, surfel shape and
// radius, a hash of the surfels it was built over), the node and index arrays, and a
// checksum. Little-endian hosts only; the loader refuses anything else it cannot verify.

#include <cstdint>
#include <string>
#include <string_view>

#include "bde/kdtree/point_tree.h"
#include "bde/kdtree/surfel_tree.h"

namespace bde::kdtree {

/// What the file records about the surfels, beyond the tree itself.
struct TreeFileInfo {
    SurfelShape shape = SurfelShape::Disc;
    std::uint64_t surfelCount = 0;
    std::uint64_t surfelHash = 0;  ///< hashSurfels() of the surfels the tree indexes
    float uniformRadius = 0.0f;    ///< the radius of every surfel, or NaN if per point
    Eigen::AlignedBox3f bounds;    ///< the tree's bounds as the file states them
};

/// FNV-1a (64 bit) over the centres, normals (discs) and radii of the surfels: a tree is
/// only valid for the surfels it was built over.
std::uint64_t hashSurfels(const SurfelView& surfels);

/// The file's bytes.
std::string encodeSurfelTree(const SurfelTree& tree, const TreeFileInfo& info);

/// Reads a tree file's bytes (`name` for messages). Throws InputError on a wrong magic,
/// version or node size, truncation, a failed checksum, or an inconsistent node array.
SurfelTree decodeSurfelTree(std::string_view bytes, const std::string& name, TreeFileInfo& info);

/// Throws InputError (naming the tree file) unless the file's record matches `surfels`:
/// count, shape and hash.
void checkTreeMatches(const TreeFileInfo& info, const SurfelView& surfels, const std::string& name);

/// What a point-tree file records about its cloud (bde-kdbuild --points, bde-normals --tree).
struct PointTreeFileInfo {
    std::uint64_t pointCount = 0;
    std::uint64_t pointHash = 0;  ///< hashPoints() of the positions
};

/// FNV-1a (64 bit) over the positions.
std::uint64_t hashPoints(const float* xyz, std::size_t n);

/// A point tree's file (same layout as the surfel tree's, kind "points"; the points in
/// leaf order are not saved but copied back from the cloud by attachPoints).
std::string encodePointTree(const PointTree& tree, std::size_t pointCount, std::uint64_t pointHash);

/// Reads a point-tree file; InputError for anything wrong (as decodeSurfelTree), and for a
/// surfel tree given where a point tree is expected.
PointTree decodePointTree(std::string_view bytes, const std::string& name, PointTreeFileInfo& info);

/// Checks the file's record against the cloud (InputError naming the tree file otherwise)
/// and fills the tree's points in leaf order.
void attachPoints(PointTree& tree, const PointTreeFileInfo& info, const float* xyz, std::size_t n,
                  const std::string& name);

}  // namespace bde::kdtree
