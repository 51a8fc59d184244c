// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Weighted least-squares normal estimation after the thesis (chapter 7) and, for r = 0
// with centroid centring, exactly PCL's NormalEstimation (Rusu 2009, 4.3): the scatter
// matrix's eigenvector of the smallest eigenvalue, curvature = lambda_0 / sum lambda.
// The matrix is accumulated in double around the query point, which keeps it accurate
// for small neighbourhoods far from the origin, and solved in closed form
// (Eigen's computeDirect), falling back to the iterative solver if that goes wrong.
#include "bde/normals/normal_estimation.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "bde/core/error.h"
#include "bde/kdtree/point_tree.h"

namespace bde::normals {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

void validate(const NormalOptions& o) {
    if (o.k == 0 && !(o.radius > 0))
        throw UsageError("give a neighbour count k, a radius, or both");
    if (o.radius < 0 || !std::isfinite(o.radius)) throw UsageError("the radius must be positive");
    if (o.minDistance < 0 || !std::isfinite(o.minDistance))
        throw UsageError("the minimum distance must be zero or positive");
    if (o.weightExponent < 0 || !std::isfinite(o.weightExponent))
        throw UsageError("the weight exponent must be zero or positive");
    if (o.threads < 0) throw UsageError("threads must be 0 (all cores) or more");
}

// Fits the normal of point q from its neighbours; false if fewer than 3 remain.
bool fitNormal(const float* xyz, const float* q, const std::uint32_t* neighbours, std::size_t count,
               const NormalOptions& o, float* normal, float& curvature) {
    const double r = o.weightExponent;
    const double minD2 = double(o.minDistance) * o.minDistance;
    const Eigen::Vector3d qd(q[0], q[1], q[2]);
    // Pass 1: weights and the weighted centroid, relative to q.
    double weightSum = 0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::size_t used = 0;
    auto weightOf = [&](const Eigen::Vector3d& rel, double& w) {
        const double d2 = rel.squaredNorm();
        if (d2 < minD2) return false;
        if (r == 0) {
            w = 1;
            return true;
        }
        if (d2 == 0) return false;  // d^(-r) is infinite: the point itself is left out
        w = std::pow(d2, -0.5 * r);
        return true;
    };
    for (std::size_t j = 0; j < count; ++j) {
        const float* p = xyz + 3 * std::size_t(neighbours[j]);
        const Eigen::Vector3d rel = Eigen::Vector3d(p[0], p[1], p[2]) - qd;
        double w;
        if (!weightOf(rel, w)) continue;
        weightSum += w;
        sum += w * rel;
        ++used;
    }
    if (used < 3) return false;
    const Eigen::Vector3d c = o.centering == Centering::Centroid ? Eigen::Vector3d(sum / weightSum)
                                                                 : Eigen::Vector3d::Zero();
    // Pass 2: the scatter matrix about c.
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    for (std::size_t j = 0; j < count; ++j) {
        const float* p = xyz + 3 * std::size_t(neighbours[j]);
        const Eigen::Vector3d rel = Eigen::Vector3d(p[0], p[1], p[2]) - qd;
        double w;
        if (!weightOf(rel, w)) continue;
        const Eigen::Vector3d e = rel - c;
        m.noalias() += w * e * e.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(m);
    Eigen::Vector3d values = solver.eigenvalues();
    Eigen::Vector3d n = solver.eigenvectors().col(0);
    if (!(values.allFinite() && n.allFinite() && std::abs(n.norm() - 1) < 1e-6)) {
        solver.compute(m);  // the iterative solver: slower, sure
        values = solver.eigenvalues();
        n = solver.eigenvectors().col(0);
    }
    n.normalize();
    const double total = values.sum();
    if (!(total > 0)) return false;  // every neighbour at one place: no plane to fit
    for (int a = 0; a < 3; ++a) normal[a] = static_cast<float>(n[a]);
    curvature = static_cast<float>(std::max(0.0, values[0]) / total);
    return true;
}

bool isFinitePoint(const float* p) {
    return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

int threadCount(const NormalOptions& o) {
    return o.threads > 0 ? o.threads : omp_get_max_threads();
}

NormalResult emptyResult(std::size_t n) {
    NormalResult r;
    r.normals.assign(3 * n, kNaN);
    r.curvature.assign(n, kNaN);
    return r;
}

// Brute-force neighbourhood of point i: the thesis's unaccelerated path, O(n) per point.
std::size_t bruteNeighbours(const float* xyz, std::size_t n, const float* q, const NormalOptions& o,
                            std::vector<std::pair<float, std::uint32_t>>& scratch,
                            std::vector<std::uint32_t>& out) {
    scratch.clear();
    const float r2 = o.radius * o.radius;
    for (std::size_t j = 0; j < n; ++j) {
        const float* p = xyz + 3 * j;
        if (!isFinitePoint(p)) continue;
        const float dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
        const float d = dx * dx + dy * dy + dz * dz;
        if (o.radius > 0 && !(d < r2)) continue;
        scratch.push_back({d, static_cast<std::uint32_t>(j)});
    }
    if (o.k > 0 && scratch.size() > o.k) {
        std::nth_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(o.k),
                         scratch.end());
        scratch.resize(o.k);
    }
    out.clear();
    for (const auto& s : scratch) out.push_back(s.second);
    return out.size();
}

// Reports the chunk of kChunk queries that index s ends (the loops' OpenMP chunks).
constexpr long kChunk = 1024;
void chunkDone(ProgressMeter& meter, long s) {
    if (s % kChunk == kChunk - 1) meter.add(kChunk);
}

NormalResult bruteForceNormals(const float* xyz, std::size_t n, const NormalOptions& o,
                               ProgressMeter& meter) {
    NormalResult result = emptyResult(n);
    std::size_t failed = 0;
#pragma omp parallel num_threads(threadCount(o)) reduction(+ : failed)
    {
        std::vector<std::pair<float, std::uint32_t>> scratch;
        std::vector<std::uint32_t> nb;
#pragma omp for schedule(dynamic, kChunk)
        for (long i = 0; i < long(n); ++i) {
            const float* q = xyz + 3 * i;
            chunkDone(meter, i);
            if (!isFinitePoint(q)) {
                ++failed;
                continue;
            }
            const std::size_t count = bruteNeighbours(xyz, n, q, o, scratch, nb);
            if (!fitNormal(xyz, q, nb.data(), count, o, &result.normals[3 * i],
                           result.curvature[i]))
                ++failed;
        }
    }
    result.failed = failed;
    return result;
}

// The neighbourhood search of one thread: the k nearest (within the radius when both are
// given), or every point within the radius; its buffers are reused query after query.
class TreeNeighbours {
  public:
    explicit TreeNeighbours(std::size_t k) : idx_(k), dist_(k) {}

    /// Finds q's neighbours in `tree`; returns how many, at `neighbours`.
    std::size_t find(const kdtree::PointTree& tree, const float* q, const NormalOptions& o,
                     const std::uint32_t*& neighbours) {
        if (o.k > 0) {
            std::size_t count = kdtree::knnSearch(tree, q, o.k, idx_.data(), dist_.data());
            if (o.radius > 0) {  // hybrid: the k nearest, within the radius
                const float r2 = o.radius * o.radius;
                while (count > 0 && !(dist_[count - 1] < r2)) --count;
            }
            neighbours = idx_.data();
            return count;
        }
        kdtree::radiusSearch(tree, q, o.radius, found_);
        nb_.clear();
        for (const auto& f : found_) nb_.push_back(f.index);
        neighbours = nb_.data();
        return nb_.size();
    }

  private:
    std::vector<std::uint32_t> idx_;
    std::vector<float> dist_;
    std::vector<kdtree::Neighbor> found_;
    std::vector<std::uint32_t> nb_;
};

NormalResult treeNormals(const float* xyz, std::size_t n, const NormalOptions& o,
                         ProgressMeter& meter) {
    NormalResult result = emptyResult(n);
    kdtree::PointTree built;
    if (!o.tree) built = kdtree::buildPointTree(xyz, n);
    const kdtree::PointTree& tree = o.tree ? *o.tree : built;
    std::size_t failed = n - tree.size();  // invalid points are not indexed
    // Queries go in the tree's leaf order: neighbouring queries touch the same nodes and
    // leaves, which keeps them in cache (2-5x faster than file order on large clouds).
    const std::uint32_t* order = tree.indices.data();
    const long queries = static_cast<long>(tree.size());
#pragma omp parallel num_threads(threadCount(o)) reduction(+ : failed)
    {
        TreeNeighbours search(o.k);
#pragma omp for schedule(dynamic, kChunk)
        for (long s = 0; s < queries; ++s) {
            const std::uint32_t i = order[s];
            const float* q = xyz + 3 * std::size_t(i);
            chunkDone(meter, s);
            const std::uint32_t* neighbours = nullptr;
            const std::size_t count = search.find(tree, q, o, neighbours);
            if (!fitNormal(xyz, q, neighbours, count, o, &result.normals[3 * std::size_t(i)],
                           result.curvature[i]))
                ++failed;
        }
    }
    result.failed = failed;
    return result;
}

}  // namespace

NormalResult estimateNormals(const float* xyz, std::size_t n, const NormalOptions& o) {
    validate(o);
    ProgressMeter meter(o.progress, n);
    NormalResult result = o.backend == SearchBackend::BruteForce
                              ? bruteForceNormals(xyz, n, o, meter)
                              : treeNormals(xyz, n, o, meter);
    meter.finish();
    return result;
}

NormalResult estimateNormalsAt(const float* queries, std::size_t m, const float* surface,
                               std::size_t n, const NormalOptions& o) {
    validate(o);
    if (o.backend != SearchBackend::KdTree)
        throw UsageError("normals at other points than the surface's need the k-d tree backend");
    ProgressMeter meter(o.progress, m);
    NormalResult result = emptyResult(m);
    kdtree::PointTree built;
    if (!o.tree) built = kdtree::buildPointTree(surface, n);
    const kdtree::PointTree& tree = o.tree ? *o.tree : built;
    std::size_t failed = 0;
#pragma omp parallel num_threads(threadCount(o)) reduction(+ : failed)
    {
        TreeNeighbours search(o.k);
#pragma omp for schedule(dynamic, kChunk)
        for (long i = 0; i < long(m); ++i) {
            const float* q = queries + 3 * i;
            chunkDone(meter, i);
            if (!isFinitePoint(q)) {
                ++failed;
                continue;
            }
            const std::uint32_t* neighbours = nullptr;
            const std::size_t count = search.find(tree, q, o, neighbours);
            if (!fitNormal(surface, q, neighbours, count, o, &result.normals[3 * i],
                           result.curvature[i]))
                ++failed;
        }
    }
    meter.finish();
    result.failed = failed;
    return result;
}

NormalResult estimateNormalsFromNeighbours(const float* xyz, std::size_t n,
                                           const std::vector<std::size_t>& offsets,
                                           const std::vector<std::uint32_t>& neighbours,
                                           const NormalOptions& o) {
    if (offsets.size() != n + 1 || offsets.back() != neighbours.size())
        throw InternalError("neighbour lists do not match the cloud");
    NormalResult result = emptyResult(n);
    std::size_t failed = 0;
#pragma omp parallel for schedule(dynamic, 1024) num_threads(threadCount(o)) reduction(+ : failed)
    for (long i = 0; i < long(n); ++i) {
        const float* q = xyz + 3 * i;
        if (!isFinitePoint(q) ||
            !fitNormal(xyz, q, neighbours.data() + offsets[i], offsets[i + 1] - offsets[i], o,
                       &result.normals[3 * i], result.curvature[i]))
            ++failed;
    }
    result.failed = failed;
    return result;
}

}  // namespace bde::normals
