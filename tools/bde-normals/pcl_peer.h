// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The PCL and FLANN parts of bde-normals, behind plain functions so that main.cpp (and the
// rest of BDE) never include their headers.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace bde::tool {

/// PCL's NormalEstimationOMP over xyz with k neighbours (k > 0) or a radius; normals and
/// curvature per point, NaN where PCL gives none.
void pclNormals(const std::vector<float>& xyz, std::size_t k, float radius, int threads,
                std::vector<float>& normals, std::vector<float>& curvature);

/// Neighbourhoods by FLANN's exact single k-d tree: k nearest (k > 0; within `radius` too
/// when radius > 0) or all within radius, as compressed rows for estimateNormalsFromNeighbours.
void flannNeighbours(const std::vector<float>& xyz, std::size_t k, float radius, int threads,
                     std::vector<std::size_t>& offsets, std::vector<std::uint32_t>& neighbours);

}  // namespace bde::tool
