// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/normals/compare.h"

#include <algorithm>
#include <cmath>

#include "bde/kdtree/point_tree.h"

namespace bde::normals {

namespace {

// The cosine of the angle between a and b (signed); NaN when either is degenerate.
double cosineOf(const float* p, const float* q) {
    const double na = std::sqrt(double(p[0]) * p[0] + double(p[1]) * p[1] + double(p[2]) * p[2]);
    const double nb = std::sqrt(double(q[0]) * q[0] + double(q[1]) * q[1] + double(q[2]) * q[2]);
    if (!(na > 0 && nb > 0 && std::isfinite(na) && std::isfinite(nb))) return NAN;
    return (double(p[0]) * q[0] + double(p[1]) * q[1] + double(p[2]) * q[2]) / (na * nb);
}

double degreesOfCosine(double dot) {
    return std::acos(std::min(1.0, std::abs(dot))) * 180.0 / M_PI;
}

}  // namespace

double angleDegrees(const float* a, const float* b) {
    const double dot = cosineOf(a, b);
    return std::isnan(dot) ? NAN : degreesOfCosine(dot);
}

std::vector<float> anglesDegrees(const float* a, const float* b, std::size_t n) {
    std::vector<float> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = float(angleDegrees(a + 3 * i, b + 3 * i));
    return out;
}

AngleStatistics compareNormals(const float* a, const float* b, std::size_t n) {
    AngleStatistics s;
    std::vector<double> angles;
    angles.reserve(n);
    std::size_t opposite = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double dot = cosineOf(a + 3 * i, b + 3 * i);
        if (std::isnan(dot)) continue;
        opposite += dot < 0;
        angles.push_back(degreesOfCosine(dot));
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

std::vector<float> matchNormalsByPosition(const float* positions, std::size_t n,
                                          const float* refPositions, const float* refNormals,
                                          std::size_t refCount, float tolerance,
                                          std::size_t& matched) {
    const kdtree::PointTree tree = kdtree::buildPointTree(refPositions, refCount);
    std::vector<float> out(3 * n, NAN);
    matched = 0;
    for (std::size_t i = 0; i < n; ++i) {
        std::uint32_t j;
        float d2;
        if (kdtree::knnSearch(tree, positions + 3 * i, 1, &j, &d2) == 1 &&
            d2 <= tolerance * tolerance) {
            std::copy_n(refNormals + 3 * std::size_t(j), 3, &out[3 * i]);
            ++matched;
        }
    }
    return out;
}

}  // namespace bde::normals
