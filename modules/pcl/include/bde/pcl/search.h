// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// bde::pcl::Search: a pcl::search::Search backed by BDE's point tree, for PCL algorithms
// that take a searcher (Euclidean cluster extraction, region growing, moving least
// squares, PCL's own feature estimation):
//
//   auto tree = std::make_shared<bde::pcl::Search<pcl::PointXYZ>>();
//   pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
//   ec.setSearchMethod(tree);  // instead of pcl::search::KdTree
//
// Exact like PCL's KdTree (FLANN): the k nearest, or every point strictly within the
// radius, closest first, equal distances in the order the tree finds them; points with a
// NaN or Inf coordinate are never returned, and a query with one finds nothing.

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <pcl/search/search.h>

#include "bde/kdtree/point_tree.h"

namespace bde::pcl {

template <typename PointT>
class Search : public ::pcl::search::Search<PointT> {
    using Base = ::pcl::search::Search<PointT>;

  public:
    using typename Base::IndicesConstPtr;
    using typename Base::PointCloudConstPtr;

    /// Results are always sorted, closest first (`sorted` is kept for getSortedResults).
    explicit Search(bool sorted = true) : Base("bde::pcl::Search", sorted) {}

    /// Builds the tree over the cloud's points (those of `indices` when given; results are
    /// indices into the cloud either way).
    void setInputCloud(const PointCloudConstPtr& cloud,
                       const IndicesConstPtr& indices = IndicesConstPtr()) override {
        this->input_ = cloud;
        this->indices_ = indices;
        const std::size_t m = indices ? indices->size() : cloud->size();
        std::vector<float> xyz(3 * m);
        cloudIndex_.resize(m);
        for (std::size_t i = 0; i < m; ++i) {
            cloudIndex_[i] = indices ? (*indices)[i] : ::pcl::index_t(i);
            const PointT& p = (*cloud)[std::size_t(cloudIndex_[i])];
            xyz[3 * i] = p.x;
            xyz[3 * i + 1] = p.y;
            xyz[3 * i + 2] = p.z;
        }
        tree_ = kdtree::buildPointTree(xyz.data(), m);
    }

    int nearestKSearch(const PointT& point, int k, ::pcl::Indices& indices,
                       std::vector<float>& sqDistances) const override {
        indices.clear();
        sqDistances.clear();
        if (k <= 0 || !isFinite(point)) return 0;
        const float q[3] = {point.x, point.y, point.z};
        indices.resize(std::size_t(k));
        sqDistances.resize(std::size_t(k));
        // The tree's indices go straight into `indices` (index_t is a 32-bit integer, which
        // may alias uint32_t), then become cloud indices in place: no allocation per query.
        static_assert(sizeof(::pcl::index_t) == sizeof(std::uint32_t));
        auto* found = reinterpret_cast<std::uint32_t*>(indices.data());
        const std::size_t n =
            kdtree::knnSearch(tree_, q, std::size_t(k), found, sqDistances.data());
        for (std::size_t i = 0; i < n; ++i) indices[i] = cloudIndex_[found[i]];
        indices.resize(n);
        sqDistances.resize(n);
        return int(n);
    }

    /// max_nn > 0 keeps the max_nn closest, as PCL's KdTree does.
    int radiusSearch(const PointT& point, double radius, ::pcl::Indices& indices,
                     std::vector<float>& sqDistances, unsigned int max_nn = 0) const override {
        indices.clear();
        sqDistances.clear();
        if (!(radius > 0) || !isFinite(point)) return 0;
        const float q[3] = {point.x, point.y, point.z};
        // One buffer per thread: PCL's OpenMP estimators query one searcher from many.
        thread_local std::vector<kdtree::Neighbor> within;
        kdtree::radiusSearch(tree_, q, float(radius), within);
        const std::size_t n =
            max_nn > 0 && within.size() > max_nn ? std::size_t(max_nn) : within.size();
        indices.resize(n);
        sqDistances.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            indices[i] = cloudIndex_[within[i].index];
            sqDistances[i] = within[i].sqDistance;
        }
        return int(n);
    }

  private:
    static bool isFinite(const PointT& p) {
        return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    }

    kdtree::PointTree tree_;
    std::vector<::pcl::index_t> cloudIndex_;  // tree point -> cloud index
};

}  // namespace bde::pcl
