// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The two shapes a point is rendered as (the thesis's chapter 8): an oriented disc of its
// normal and radius, two-sided, or a sphere of its radius. One enum for the scene's
// setting (<render surfel="disc|sphere">), the trees that index surfels, and their files.

#include <cstdint>

namespace bde {

enum class SurfelShape : std::uint8_t { Disc, Sphere };

}  // namespace bde
