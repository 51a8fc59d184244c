// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Weighted least-squares normal estimation after the thesis (chapter 7) and, for r = 0
// with centroid centring, exactly PCL's NormalEstimation (Rusu 2009, 4.3): the scatter
// matrix's eigenvector of the smallest eigenvalue, curvature = lambda_0 / sum lambda.
// The matrix is accumulated in double around the query point, which keeps it accurate
// for small neighbourhoods far from the origin, and solved in closed form
// (Eigen's computeDirect), falling back to the iterative solver if that goes wrong.
#include "bde/normals/normal_estimation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "bde/core/error.h"
#include "bde/core/threads.h"
#include "bde/core/timing.h"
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

// Queries per OpenMP chunk (and per NeighbourBatch); the chunk that index s ends is
// reported to the progress meter.
constexpr long kChunk = 1024;
void chunkDone(ProgressMeter& meter, long s) {
    if (s % kChunk == kChunk - 1) meter.add(kChunk);
}

NormalResult bruteForceNormals(const float* xyz, std::size_t n, const NormalOptions& o,
                               ProgressMeter& meter) {
    NormalResult result = emptyResult(n);
    std::size_t failed = 0;
#pragma omp parallel reduction(+ : failed)
    {
        std::vector<std::pair<float, std::uint32_t>> scratch;
        std::vector<std::uint32_t> nb;
#pragma omp for schedule(dynamic, kChunk)
        for (long i = 0; i < long(n); ++i) {
            const float* q = xyz + 3 * i;
            chunkDone(meter, i);
            if (meter.stopped()) continue;  // the progress threw: the rest is skipped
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

// The neighbourhoods of a run of queries, found before any of them is fitted: the two
// phases are timed apart (NormalTimings), and each stays in the instruction cache for a
// whole run. (Bounding each k-NN search by the previous query's neighbours, which are
// close in leaf order, made the searches 10% slower on scan-ordered clouds: the walk
// visits about the same cells, and every step pays the extra comparison.)
class NeighbourBatch {
  public:
    NeighbourBatch(const kdtree::PointTree& tree, const NormalOptions& o)
        : tree_(tree), o_(o), dist_(o.k) {
        flat_.reserve(kChunk * o.k);
    }

    void clear() {
        flat_.clear();
        offsets_.assign(1, 0);
    }
    const std::uint32_t* neighbours(std::size_t j) const { return flat_.data() + offsets_[j]; }
    std::size_t count(std::size_t j) const { return offsets_[j + 1] - offsets_[j]; }

    /// Appends q's neighbours: the k nearest (within the radius when both are given), or
    /// every point within the radius.
    void find(const float* q) {
        if (o_.k > 0) {
            const std::size_t at = flat_.size();
            flat_.resize(at + o_.k);
            std::size_t count = kdtree::knnSearch(tree_, q, o_.k, &flat_[at], dist_.data());
            if (o_.radius > 0) {  // hybrid: the k nearest, within the radius
                const float r2 = o_.radius * o_.radius;
                while (count > 0 && !(dist_[count - 1] < r2)) --count;
            }
            flat_.resize(at + count);
        } else {
            kdtree::radiusSearch(tree_, q, o_.radius, found_);
            for (const auto& f : found_) flat_.push_back(f.index);
        }
        offsets_.push_back(flat_.size());
    }

  private:
    const kdtree::PointTree& tree_;
    const NormalOptions& o_;
    std::vector<float> dist_;
    std::vector<kdtree::Neighbor> found_;
    std::vector<std::uint32_t> flat_;
    std::vector<std::size_t> offsets_{0};
};

// Normals at queries (m points; query s is point order[s] of `queries`, or s itself
// without an order) from their neighbours among the surface points the tree indexes,
// written to result at the query's index. Returns the queries left NaN.
std::size_t fitAtQueries(const kdtree::PointTree& tree, const float* surface, const float* queries,
                         const std::uint32_t* order, std::size_t m, const NormalOptions& o,
                         ProgressMeter& meter, NormalResult& result) {
    const long batches = static_cast<long>((m + kChunk - 1) / kChunk);
    std::size_t failed = 0;
    double querySeconds = 0, fitSeconds = 0;
#pragma omp parallel reduction(+ : failed, querySeconds, fitSeconds)
    {
        NeighbourBatch batch(tree, o);
        std::vector<std::uint32_t> ids;
#pragma omp for schedule(dynamic, 1)
        for (long b = 0; b < batches; ++b) {
            if (meter.stopped()) continue;  // the progress threw: the rest is skipped
            const std::size_t first = std::size_t(b) * kChunk;
            const std::size_t last = std::min(m, first + kChunk);
            const auto start = Clock::now();
            batch.clear();
            ids.clear();
            for (std::size_t s = first; s < last; ++s) {
                const std::uint32_t i = order ? order[s] : static_cast<std::uint32_t>(s);
                if (!isFinitePoint(queries + 3 * std::size_t(i))) {
                    ++failed;
                    continue;
                }
                ids.push_back(i);
                batch.find(queries + 3 * std::size_t(i));
            }
            const auto searched = Clock::now();
            for (std::size_t j = 0; j < ids.size(); ++j) {
                const std::size_t i = ids[j];
                if (!fitNormal(surface, queries + 3 * i, batch.neighbours(j), batch.count(j), o,
                               &result.normals[3 * i], result.curvature[i]))
                    ++failed;
            }
            querySeconds += std::chrono::duration<double>(searched - start).count();
            fitSeconds += secondsSince(searched);
            meter.add(last - first);
        }
    }
    result.seconds.queries += querySeconds;
    result.seconds.fit += fitSeconds;
    return failed;
}

// The tree of the options, or one built over `surface` into `built` (timed).
const kdtree::PointTree& treeOf(const float* surface, std::size_t n, const NormalOptions& o,
                                kdtree::PointTree& built, NormalResult& result) {
    if (o.tree) return *o.tree;
    const auto start = Clock::now();
    built = kdtree::buildPointTree(surface, n);
    result.seconds.tree = secondsSince(start);
    return built;
}

NormalResult treeNormals(const float* xyz, std::size_t n, const NormalOptions& o,
                         ProgressMeter& meter) {
    NormalResult result = emptyResult(n);
    kdtree::PointTree built;
    const kdtree::PointTree& tree = treeOf(xyz, n, o, built, result);
    // Queries go in the tree's leaf order: neighbouring queries touch the same nodes and
    // leaves, which keeps them in cache (2-5x faster than file order on large clouds).
    // Invalid points are not indexed, so not queried.
    result.failed =
        n - tree.size() +
        fitAtQueries(tree, xyz, xyz, tree.indices.data(), tree.size(), o, meter, result);
    return result;
}

}  // namespace

NormalResult estimateNormals(const float* xyz, std::size_t n, const NormalOptions& o) {
    validate(o);
    const ThreadBudget budget(o.threads);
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
    const ThreadBudget budget(o.threads);
    ProgressMeter meter(o.progress, m);
    NormalResult result = emptyResult(m);
    kdtree::PointTree built;
    const kdtree::PointTree& tree = treeOf(surface, n, o, built, result);
    result.failed = fitAtQueries(tree, surface, queries, nullptr, m, o, meter, result);
    meter.finish();
    return result;
}

NormalResult estimateNormalsFromNeighbours(const float* xyz, std::size_t n,
                                           const std::vector<std::size_t>& offsets,
                                           const std::vector<std::uint32_t>& neighbours,
                                           const NormalOptions& o) {
    if (offsets.size() != n + 1 || offsets.back() != neighbours.size())
        throw InternalError("neighbour lists do not match the cloud");
    const ThreadBudget budget(o.threads);
    NormalResult result = emptyResult(n);
    std::size_t failed = 0;
#pragma omp parallel for schedule(dynamic, 1024) reduction(+ : failed)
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
