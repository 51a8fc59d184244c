// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Conversions between bde::PointCloud and pcl::PointCloud<PointT> for every PCL point type
// with x y z: the normals, colour, intensity and curvature that PointT has go along
// (PointXYZ, PointXYZI, PointXYZRGB, PointXYZRGBA, PointNormal, PointXYZRGBNormal,
// PointXYZINormal, ...). Organized clouds keep their width x height and NaN points stay
// where they are, as PCL keeps them.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "bde/core/point_cloud.h"

namespace bde::pcl {

/// BDE's cloud of a PCL cloud: positions (origin zero: PCL's coordinates are float), and
/// normals, colours, intensity and curvature when PointT has them; the sensor origin and
/// orientation become the viewpoint.
template <typename PointT>
PointCloud fromPcl(const ::pcl::PointCloud<PointT>& in) {
    namespace traits = ::pcl::traits;
    PointCloud out;
    const std::size_t n = in.size();
    out.positions.resize(3 * n);
    if constexpr (traits::has_normal_v<PointT>) out.normals.resize(3 * n);
    if constexpr (traits::has_color_v<PointT>) out.colors.resize(3 * n);
    if constexpr (traits::has_intensity_v<PointT>) out.intensity.resize(n);
    if constexpr (traits::has_curvature_v<PointT>) out.curvature.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const PointT& p = in[i];
        const float xyz[3] = {p.x, p.y, p.z};
        std::copy(xyz, xyz + 3, &out.positions[3 * i]);
        if constexpr (traits::has_normal_v<PointT>) {
            const float normal[3] = {p.normal_x, p.normal_y, p.normal_z};
            std::copy(normal, normal + 3, &out.normals[3 * i]);
        }
        if constexpr (traits::has_color_v<PointT>) {
            const std::uint8_t rgb[3] = {p.r, p.g, p.b};
            std::copy(rgb, rgb + 3, &out.colors[3 * i]);
        }
        if constexpr (traits::has_intensity_v<PointT>) out.intensity[i] = p.intensity;
        if constexpr (traits::has_curvature_v<PointT>) out.curvature[i] = p.curvature;
    }
    const bool organized = in.height > 1 && std::size_t(in.width) * in.height == n;
    out.width = organized ? in.width : std::uint32_t(n);
    out.height = organized ? in.height : 1;
    out.viewpoint.position = in.sensor_origin_.template head<3>();
    out.viewpoint.orientation = in.sensor_orientation_;
    return out;
}

/// PCL's cloud of BDE's: the fields PointT has are filled from the cloud's attributes (0
/// where the cloud has none; alpha 255), coordinates as origin + position in float (a
/// georeferenced cloud loses what float cannot hold, as PCL's own readers lose it). The
/// viewpoint becomes the sensor origin and orientation; is_dense says whether every point
/// is finite.
template <typename PointT>
void toPcl(const PointCloud& in, ::pcl::PointCloud<PointT>& out) {
    namespace traits = ::pcl::traits;
    const std::size_t n = in.size();
    out.resize(n);
    const bool shifted = !in.origin.isZero(0);
    bool dense = true;
    for (std::size_t i = 0; i < n; ++i) {
        PointT& p = out[i];
        const float* xyz = &in.positions[3 * i];
        if (shifted) {
            p.x = float(in.origin.x() + xyz[0]);
            p.y = float(in.origin.y() + xyz[1]);
            p.z = float(in.origin.z() + xyz[2]);
        } else {  // as they are: -0 stays -0
            p.x = xyz[0];
            p.y = xyz[1];
            p.z = xyz[2];
        }
        dense = dense && std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
        if constexpr (traits::has_normal_v<PointT>) {
            const bool has = in.hasNormals();
            p.normal_x = has ? in.normals[3 * i] : 0.0f;
            p.normal_y = has ? in.normals[3 * i + 1] : 0.0f;
            p.normal_z = has ? in.normals[3 * i + 2] : 0.0f;
        }
        if constexpr (traits::has_color_v<PointT>) {
            const bool has = in.hasColors();
            p.r = has ? in.colors[3 * i] : 0;
            p.g = has ? in.colors[3 * i + 1] : 0;
            p.b = has ? in.colors[3 * i + 2] : 0;
            p.a = 255;
        }
        if constexpr (traits::has_intensity_v<PointT>)
            p.intensity = in.hasIntensity() ? in.intensity[i] : 0.0f;
        if constexpr (traits::has_curvature_v<PointT>)
            p.curvature = in.hasCurvature() ? in.curvature[i] : 0.0f;
    }
    out.width = in.isOrganized() ? in.width : std::uint32_t(n);
    out.height = in.isOrganized() ? in.height : 1;
    out.is_dense = dense;
    out.sensor_origin_ << in.viewpoint.position, 0.0f;
    out.sensor_orientation_ = in.viewpoint.orientation;
}

}  // namespace bde::pcl
