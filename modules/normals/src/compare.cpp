// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/normals/compare.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace bde::normals {

AngleStatistics compareNormals(const float* a, const float* b, std::size_t n) {
    AngleStatistics s;
    std::vector<double> angles;
    angles.reserve(n);
    std::size_t opposite = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const float* p = a + 3 * i;
        const float* q = b + 3 * i;
        const double na =
            std::sqrt(double(p[0]) * p[0] + double(p[1]) * p[1] + double(p[2]) * p[2]);
        const double nb =
            std::sqrt(double(q[0]) * q[0] + double(q[1]) * q[1] + double(q[2]) * q[2]);
        if (!(na > 0 && nb > 0 && std::isfinite(na) && std::isfinite(nb))) continue;
        const double dot =
            (double(p[0]) * q[0] + double(p[1]) * q[1] + double(p[2]) * q[2]) / (na * nb);
        opposite += dot < 0;
        angles.push_back(std::acos(std::min(1.0, std::abs(dot))) * 180.0 / M_PI);
    }
    s.compared = angles.size();
    if (angles.empty()) return s;
    double sum = 0;
    for (double x : angles) sum += x;
    s.meanDegrees = sum / double(angles.size());
    std::sort(angles.begin(), angles.end());
    auto at = [&](double f) {
        return angles[std::min(angles.size() - 1, std::size_t(f * double(angles.size())))];
    };
    s.medianDegrees = at(0.5);
    s.p95Degrees = at(0.95);
    s.maxDegrees = angles.back();
    s.signDisagreement = double(opposite) / double(angles.size());
    return s;
}

}  // namespace bde::normals
