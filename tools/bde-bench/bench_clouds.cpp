// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bench_clouds.h"

#include <cmath>
#include <random>

namespace bde::bench {

PointCloud wavySurface(std::size_t n) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    PointCloud c;
    c.positions.resize(3 * n);
    c.normals.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
        float x = u(rng), y = u(rng);
        float z = 0.1f * std::sin(3 * x) * std::cos(2 * y);
        Eigen::Vector3f g(-0.3f * std::cos(3 * x) * std::cos(2 * y),
                          0.2f * std::sin(3 * x) * std::sin(2 * y), 1.0f);
        g.normalize();
        for (int k = 0; k < 3; ++k) c.normals[3 * i + k] = g[k];
        c.positions[3 * i] = x;
        c.positions[3 * i + 1] = y;
        c.positions[3 * i + 2] = z;
    }
    c.width = static_cast<std::uint32_t>(n);
    return c;
}

}  // namespace bde::bench
