// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Where a scan was seen from: the sensor's viewpoint as files record it, and the pinhole
// of the depth camera an organized cloud came from, fitted to its grid, so that a first
// look can show a scan as its sensor saw it.

#include <cstddef>
#include <cstdint>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace bde {

/// Where the sensor stood (PCD's VIEWPOINT): position and orientation in cloud coordinates.
struct Viewpoint {
    Eigen::Vector3f position = Eigen::Vector3f::Zero();
    Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
    bool isDefault() const;
};

/// A pinhole camera, its frame PCL's for depth cameras (x right, y down, z forward): the
/// point (x, y, z) of that frame lies at column fx x / z + cx and row fy y / z + cy of a
/// width x height grid whose pixel centres are the integers. `pose` places the frame in
/// cloud coordinates.
struct Pinhole {
    double fx = 0, fy = 0, cx = 0, cy = 0;
    std::uint32_t width = 0, height = 0;
    Viewpoint pose;
};

namespace detail {

/// The sums of a least-squares line t = a u + b (PinholeFit's).
struct PinholeLine {
    double u = 0, uu = 0, t = 0, ut = 0, tt = 0;
    void add(double uValue, double tValue);
    /// a, b and the root mean square residual over n points; false if degenerate.
    bool solve(double n, double& a, double& b, double& rms) const;
};

/// One frame PinholeFit tries: its pose, and the sums of the grid's points in it. (Outside
/// the class: clang cannot put a nested class with default member initializers in a
/// std::optional member of the class that encloses it.)
struct PinholeFrame {
    Viewpoint pose;
    Eigen::Matrix3d toFrame = Eigen::Matrix3d::Identity();
    std::size_t valid = 0;
    bool behind = false;
    PinholeLine column, row;
};

}  // namespace detail

/// Fits a Pinhole to the points of an organized cloud given one at a time in grid order
/// (point i at column i % width, row i / width), as least squares of column against x / z
/// and of row against y / z over the valid points (finite coordinates). It tries two
/// frames: the cloud's own, as depth cameras write their images (PCL's VIEWPOINT then only
/// places the image in a larger scene: the bundled table scan's is a half turn about x),
/// and the viewpoint's, for an image moved into a scene's coordinates with its sensor's
/// pose. The sums are all it keeps, so it streams.
class PinholeFit {
  public:
    /// `viewpoint`: the cloud's, in the coordinates the points will be given in.
    PinholeFit(std::uint32_t width, std::uint32_t height, const Viewpoint& viewpoint = {});

    /// Point `index` of the grid, in cloud coordinates; non-finite ones are holes.
    void add(std::size_t index, const Eigen::Vector3d& point);

    /// The pinhole of the first frame the grid fits (its own, then the viewpoint's), or
    /// nullopt when it is no pinhole's image in either: fewer than kMinPoints valid points,
    /// one not in front of the camera (z <= 0), a focal length that is not positive (a
    /// mirrored grid) or a root mean square residual above kMaxResidual pixels along either
    /// axis (a spinning lidar's rings, say, whose columns follow the azimuth, not x / z).
    std::optional<Pinhole> result() const;

    static constexpr std::size_t kMinPoints = 16;
    static constexpr double kMaxResidual = 0.5;  ///< pixels

  private:
    using Frame = detail::PinholeFrame;
    void add(Frame& frame, std::size_t index, const Eigen::Vector3d& point);
    std::optional<Pinhole> result(const Frame& frame) const;

    std::uint32_t width_, height_;
    Frame own_;
    std::optional<Frame> posed_;
};

}  // namespace bde
