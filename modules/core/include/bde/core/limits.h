// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The ranges every tool and the scene file accept for counts, in one place: beyond them
// a run would not finish or would abort inside a library (libgomp on 100,000 threads).

#include <cstddef>

namespace bde {

/// The most threads any option or setting takes (0 means all cores).
constexpr int kMaxThreads = 1024;
/// The most paths per pixel (the scene contract's samples, bde-render --samples).
constexpr int kMaxSamples = 1 << 20;
/// The most nearest neighbours of one normal fit (bde-normals -k).
constexpr long long kMaxNeighbours = 1 << 16;

/// The most surfels one scene, surfel BVH or k-d tree holds (their references are 31-bit).
constexpr std::size_t kMaxSurfels = (std::size_t(1) << 31) - 1;
/// The most points one point tree indexes (its indices are 32-bit).
constexpr std::size_t kMaxTreePoints = 0xffffffffu;
/// The most nodes, and points of one leaf, a k-d tree addresses (KdNode's 30-bit fields).
constexpr std::size_t kMaxTreeNodes = (std::size_t(1) << 30) - 1;

}  // namespace bde
