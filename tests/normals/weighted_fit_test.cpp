// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The thesis's weighted least-squares fit (chapter 7) against a reference written here,
// independently of the library: brute-force neighbourhoods, the weights theta(d) = d^(-r),
// the centroid or the point as centre, the minimum distance, radius and hybrid searches,
// in double precision with Eigen's own solver. On noisy, curved and one-sidedly sampled
// patches, where every option changes the answer (each case checks that it does), so a
// variant the library ignored could not pass.
#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "bde/normals/normal_estimation.h"

namespace bde::normals {
namespace {

struct Reference {
    Eigen::Vector3d normal = Eigen::Vector3d::Constant(NAN);
    double curvature = NAN;
};

// The fit at point q of xyz, as the thesis defines it, by brute force.
Reference referenceFit(const std::vector<float>& xyz, std::size_t q, const NormalOptions& o) {
    const std::size_t n = xyz.size() / 3;
    auto point = [&](std::size_t i) {
        return Eigen::Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    };
    const Eigen::Vector3d p = point(q);
    std::vector<std::pair<double, std::size_t>> byDistance;
    for (std::size_t i = 0; i < n; ++i) byDistance.push_back({(point(i) - p).norm(), i});
    std::sort(byDistance.begin(), byDistance.end());
    // The neighbourhood: k nearest (the point itself included), within the radius if one
    // is given; then those closer than the minimum distance (and, for r > 0, the point
    // itself) left out.
    std::vector<std::pair<double, std::size_t>> hood;
    for (const auto& [d, i] : byDistance) {
        if (o.k > 0 && hood.size() == o.k) break;
        if (o.radius > 0 && d > o.radius) break;
        hood.push_back({d, i});
    }
    std::vector<std::pair<double, Eigen::Vector3d>> weighted;
    for (const auto& [d, i] : hood) {
        if (d < o.minDistance) continue;
        if (o.weightExponent > 0 && d == 0) continue;
        weighted.push_back(
            {o.weightExponent > 0 ? std::pow(d, -double(o.weightExponent)) : 1.0, point(i)});
    }
    Reference r;
    if (weighted.size() < 3) return r;
    Eigen::Vector3d centre = p;
    if (o.centering == Centering::Centroid) {
        double total = 0;
        centre.setZero();
        for (const auto& [w, x] : weighted) {
            centre += w * x;
            total += w;
        }
        centre /= total;
    }
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    for (const auto& [w, x] : weighted) m += w * (x - centre) * (x - centre).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(m);
    r.normal = solver.eigenvectors().col(0);
    const Eigen::Vector3d l = solver.eigenvalues();
    r.curvature = l(0) / l.sum();
    return r;
}

// A noisy, curved patch: z = 0.4 x^2 - 0.3 y^2 + 0.2 x y over [0, 1]^2 (so points near its
// edges see one side only), with 1% noise in every coordinate.
std::vector<float> curvedPatch(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::normal_distribution<float> noise(0.0f, 0.01f);
    std::vector<float> xyz;
    for (std::size_t i = 0; i < n; ++i) {
        const float x = u(rng), y = u(rng);
        xyz.insert(xyz.end(), {x + noise(rng), y + noise(rng),
                               0.4f * x * x - 0.3f * y * y + 0.2f * x * y + noise(rng)});
    }
    return xyz;
}

double angleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) * 180 / M_PI;
}

// The library against the reference on every 25th point; returns the mean angle in degrees
// between the reference and `other` options' reference, to show the option matters.
double expectMatchesReference(const std::vector<float>& xyz, const NormalOptions& o,
                              const NormalOptions& other) {
    const NormalResult result = estimateNormals(xyz.data(), xyz.size() / 3, o);
    double sum = 0;
    int checked = 0, differing = 0;
    for (std::size_t q = 0; q < xyz.size() / 3; q += 25) {
        const Reference want = referenceFit(xyz, q, o);
        const Eigen::Vector3d got(result.normals[3 * q], result.normals[3 * q + 1],
                                  result.normals[3 * q + 2]);
        if (!std::isfinite(want.normal.x())) {
            EXPECT_FALSE(std::isfinite(got.x())) << "point " << q;
            continue;
        }
        EXPECT_LT(angleDegrees(got, want.normal), 1e-3) << "point " << q;
        EXPECT_NEAR(result.curvature[q], want.curvature, 1e-5 + 1e-3 * want.curvature)
            << "point " << q;
        const Reference alt = referenceFit(xyz, q, other);
        if (std::isfinite(alt.normal.x())) {
            const double a = angleDegrees(want.normal, alt.normal);
            sum += a;
            differing += a > 0.01;
        }
        ++checked;
    }
    EXPECT_GT(checked, 50);
    EXPECT_GT(differing, checked / 2) << "the option barely changes the answer here";
    return sum / std::max(checked, 1);
}

TEST(WeightedFit, WeightExponentAsTheThesisDefinesIt) {
    const std::vector<float> xyz = curvedPatch(4000, 1);
    NormalOptions plain;
    plain.k = 20;
    plain.backend = SearchBackend::BruteForce;
    for (float r : {1.0f, 2.0f}) {
        NormalOptions weighted = plain;
        weighted.weightExponent = r;
        weighted.backend = SearchBackend::KdTree;
        EXPECT_GT(expectMatchesReference(xyz, weighted, plain), 0.05) << "r = " << r;
    }
}

TEST(WeightedFit, CentringOnThePointAsTheThesisDoes) {
    const std::vector<float> xyz = curvedPatch(4000, 2);
    NormalOptions centroid;
    centroid.k = 20;
    NormalOptions point = centroid;
    point.centering = Centering::Point;
    EXPECT_GT(expectMatchesReference(xyz, point, centroid), 0.05);
    point.weightExponent = 1.0f;  // together, as the thesis's default fit
    centroid.weightExponent = 1.0f;
    EXPECT_GT(expectMatchesReference(xyz, point, centroid), 0.05);
}

TEST(WeightedFit, MinimumDistanceLeavesNeighboursOut) {
    const std::vector<float> xyz = curvedPatch(4000, 3);
    NormalOptions all;
    all.k = 20;
    NormalOptions far = all;
    far.minDistance = 0.012f;  // about the median spacing: several neighbours go
    EXPECT_GT(expectMatchesReference(xyz, far, all), 0.05);
}

TEST(WeightedFit, RadiusAndHybridNeighbourhoods) {
    const std::vector<float> xyz = curvedPatch(4000, 4);
    NormalOptions byRadius;
    byRadius.k = 0;
    byRadius.radius = 0.05f;
    NormalOptions byK;
    byK.k = 20;
    EXPECT_GT(expectMatchesReference(xyz, byRadius, byK), 0.05);
    NormalOptions hybrid = byRadius;
    hybrid.k = 12;  // at most 12 within the radius
    EXPECT_GT(expectMatchesReference(xyz, hybrid, byRadius), 0.05);
}

}  // namespace
}  // namespace bde::normals
