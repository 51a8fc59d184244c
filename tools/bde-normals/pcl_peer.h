// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The PCL and FLANN parts of bde-normals, behind plain functions so that main.cpp (and the
// rest of BDE) never include their headers. They live in a plug-in, bde-normals-pcl.so
// (pcl_peer.cpp), which pcl_peer_loader.cpp loads the first time one is called: PCL's
// libraries (PCL's io, VTK, Boost: some 50 of them) then cost their start-up (0.07 s a
// run) only to the runs of --compare-pcl and --backend flann.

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

/// Loads the plug-in now (a run that needs it checks it before any work); throws
/// InternalError, naming the paths tried, if it cannot be loaded.
void loadPclPeer();

/// What the plug-in exports, under the C name kPclPeerSymbol.
struct PclPeer {
    decltype(&pclNormals) normals;
    decltype(&flannNeighbours) neighbours;
};
inline constexpr const char* kPclPeerSymbol = "bde_normals_pcl_peer";

}  // namespace bde::tool
