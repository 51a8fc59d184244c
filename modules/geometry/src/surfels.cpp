// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/geometry/surfels.h"

#include <cmath>
#include <limits>

namespace bde {

Eigen::AlignedBox3f SurfelView::bounds(std::size_t i) const {
    const Eigen::Vector3f c = center(i);
    const float r = radius(i);
    Eigen::Vector3f extent = Eigen::Vector3f::Constant(r);
    if (shape == SurfelShape::Disc) {
        // r sqrt(1 - n_a^2), written as r sqrt(n_b^2 + n_c^2): for a disc within a few
        // degrees of axis a, 1 - n_a^2 cancels to 0 in float (n_a = cos 1e-4 rounds to 1),
        // which made the box flat where the disc still leans 1e-4 r out of its plane.
        // Below 1e-30 the squares underflow (a tilt of 1e-37 would vanish): hypot then.
        const Eigen::Vector3f n = normal(i);
        for (int a = 0; a < 3; ++a) {
            const float nb = n[(a + 1) % 3], nc = n[(a + 2) % 3], s = nb * nb + nc * nc;
            extent[a] = r * (s > 1e-30f ? std::sqrt(s) : std::hypot(nb, nc));
        }
    }
    // The ray tests accept a hit by the rounded distance of a rounded hit point, which can
    // lie a few ulps of |c| + r outside the exact surfel, and a unit normal rounded short
    // by an ulp shrinks r sqrt(n_b^2 + n_c^2) by as much: the box grows by that slack, or
    // a tree culls the hit brute force finds (a disc grazed at its rim, found by fuzzing).
    constexpr float kSlack = 4 * std::numeric_limits<float>::epsilon();
    extent = extent * (1 + kSlack) + kSlack * c.cwiseAbs();
    return {c - extent, c + extent};
}

}  // namespace bde
