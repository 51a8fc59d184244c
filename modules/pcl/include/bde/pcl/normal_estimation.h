// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// bde::pcl::NormalEstimation: pcl::NormalEstimationOMP's interface over BDE's normal
// estimation, so that a PCL program switches by changing one type:
//
//   pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne;   // before
//   bde::pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne; // after
//   ne.setInputCloud(cloud);
//   ne.setKSearch(16);
//   ne.compute(*normals);
//
// The same maths as PCL's (the covariance of the neighbourhood about its centroid, the
// eigenvector of the smallest eigenvalue, curvature lambda_0 / sum lambda; flipped towards
// the viewpoint), searched with BDE's point tree; tests/crosscheck compares both. Like
// PCL's, compute() leaves the output empty and prints an error when neither or both of
// k and radius are set or the input is missing or empty.

#include <cstdio>
#include <limits>
#include <memory>
#include <vector>

#include <pcl/pcl_base.h>
#include <pcl/point_cloud.h>

#include "bde/normals/normal_estimation.h"
#include "bde/normals/orientation.h"

namespace bde::pcl {

template <typename PointInT, typename PointOutT>
class NormalEstimation {
  public:
    using PointCloudIn = ::pcl::PointCloud<PointInT>;
    using PointCloudInConstPtr = typename PointCloudIn::ConstPtr;
    using PointCloudOut = ::pcl::PointCloud<PointOutT>;

    void setInputCloud(const PointCloudInConstPtr& cloud) { input_ = cloud; }
    PointCloudInConstPtr getInputCloud() const { return input_; }
    /// Only these points of the input get a normal (output point i is input point
    /// indices[i]); their neighbours are still searched among all of the surface.
    void setIndices(const ::pcl::IndicesPtr& indices) { indices_ = indices; }
    void setIndices(const ::pcl::IndicesConstPtr& indices) {
        indices_ = std::make_shared<::pcl::Indices>(*indices);
    }
    void setIndices(const ::pcl::PointIndicesConstPtr& indices) {
        indices_ = std::make_shared<::pcl::Indices>(indices->indices);
    }
    /// The points neighbours are searched among (default: the input).
    void setSearchSurface(const PointCloudInConstPtr& surface) { surface_ = surface; }
    /// Accepted for PCL compatibility and not used: BDE searches with its own k-d tree,
    /// exact like PCL's KdTree (an organized cloud is searched the same way).
    template <typename Searcher>
    void setSearchMethod(const Searcher&) {}
    void setKSearch(int k) { k_ = k; }
    int getKSearch() const { return k_; }
    void setRadiusSearch(double radius) { radius_ = radius; }
    double getRadiusSearch() const { return radius_; }
    void setViewPoint(float x, float y, float z) {
        viewpoint_ = {x, y, z};
        useSensorOrigin_ = false;
    }
    void getViewPoint(float& x, float& y, float& z) const {
        x = viewpoint_.x();
        y = viewpoint_.y();
        z = viewpoint_.z();
    }
    /// The viewpoint becomes the input's sensor origin at compute().
    void useSensorOriginAsViewPoint() { useSensorOrigin_ = true; }
    /// 0: all cores.
    void setNumberOfThreads(unsigned int threads = 0) { threads_ = threads; }

    /// Normals and curvature of every input point (or of the indices), NaN where there are
    /// fewer than 3 neighbours; header, width and height as PCL's Feature::compute sets
    /// them. Other fields of PointOutT are left as they were.
    void compute(PointCloudOut& output) {
        if (!canCompute()) {
            output.width = output.height = 0;
            output.clear();
            return;
        }
        const PointCloudIn& input = *input_;
        const PointCloudIn& surface = surface_ ? *surface_ : input;
        const std::vector<float> surfaceXyz = packXyz(surface, nullptr);
        const std::vector<float> queries = packXyz(input, indices_.get());
        const std::size_t m = queries.size() / 3;
        normals::NormalOptions options;
        options.k = std::size_t(k_);
        options.radius = float(radius_);
        options.threads = int(threads_);
        normals::NormalResult r =
            !indices_ && !surface_
                ? normals::estimateNormals(surfaceXyz.data(), m, options)
                : normals::estimateNormalsAt(queries.data(), m, surfaceXyz.data(),
                                             surfaceXyz.size() / 3, options);
        const Eigen::Vector3f viewpoint =
            useSensorOrigin_ ? Eigen::Vector3f(input.sensor_origin_.template head<3>())
                             : viewpoint_;
        normals::orientTowardsViewpoint(queries.data(), m, r.normals.data(), viewpoint);
        output.header = input.header;
        if (output.size() != m) output.resize(m);
        const bool all = m == input.size() && input.width * input.height != 0;
        output.width = all ? input.width : std::uint32_t(m);
        output.height = all ? input.height : 1;
        output.is_dense = r.failed == 0;
        for (std::size_t i = 0; i < m; ++i) {
            output[i].normal_x = r.normals[3 * i];
            output[i].normal_y = r.normals[3 * i + 1];
            output[i].normal_z = r.normals[3 * i + 2];
            output[i].curvature = r.curvature[i];
        }
    }

  private:
    bool canCompute() const {
        const char* problem = !input_ || input_->empty() ? "the input cloud is missing or empty"
                              : k_ != 0 && radius_ != 0  ? "both a radius and k are set"
                              : k_ <= 0 && !(radius_ > 0)
                                  ? "neither a positive k nor a positive radius is set"
                                  : nullptr;
        if (problem) std::fprintf(stderr, "[bde::pcl::NormalEstimation::compute] %s\n", problem);
        return problem == nullptr;
    }
    // x y z of the cloud's points (those of `indices` when given), packed.
    static std::vector<float> packXyz(const PointCloudIn& cloud, const ::pcl::Indices* indices) {
        const std::size_t m = indices ? indices->size() : cloud.size();
        std::vector<float> xyz(3 * m);
        for (std::size_t i = 0; i < m; ++i) {
            const PointInT& p = cloud[indices ? std::size_t((*indices)[i]) : i];
            xyz[3 * i] = p.x;
            xyz[3 * i + 1] = p.y;
            xyz[3 * i + 2] = p.z;
        }
        return xyz;
    }

    PointCloudInConstPtr input_, surface_;
    ::pcl::IndicesPtr indices_;
    int k_ = 0;
    double radius_ = 0;
    Eigen::Vector3f viewpoint_ = Eigen::Vector3f::Zero();
    bool useSensorOrigin_ = false;
    unsigned int threads_ = 0;
};

}  // namespace bde::pcl
