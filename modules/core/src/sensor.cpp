// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/core/sensor.h"

#include <algorithm>
#include <cmath>

namespace bde {

bool Viewpoint::isDefault() const {
    return position.isZero(0) && orientation.coeffs() == Eigen::Quaternionf::Identity().coeffs();
}

void detail::PinholeLine::add(double uValue, double tValue) {
    u += uValue;
    uu += uValue * uValue;
    t += tValue;
    ut += uValue * tValue;
    tt += tValue * tValue;
}

bool detail::PinholeLine::solve(double n, double& a, double& b, double& rms) const {
    // The normal equations of t = a u + b, in centred sums (less cancellation).
    const double su = uu - u * u / n, sut = ut - u * t / n, stt = tt - t * t / n;
    if (!(su > 0)) return false;
    a = sut / su;
    b = (t - a * u) / n;
    rms = std::sqrt(std::max(0.0, (stt - a * sut) / n));
    return true;
}

PinholeFit::PinholeFit(std::uint32_t width, std::uint32_t height, const Viewpoint& viewpoint)
    : width_(width), height_(height) {
    if (viewpoint.isDefault()) return;
    posed_.emplace();
    posed_->pose = viewpoint;
    posed_->toFrame = viewpoint.orientation.cast<double>().toRotationMatrix().transpose();
}

void PinholeFit::add(std::size_t index, const Eigen::Vector3d& point) {
    if (!point.allFinite()) return;
    add(own_, index, point);
    if (posed_) add(*posed_, index, point);
}

void PinholeFit::add(Frame& frame, std::size_t index, const Eigen::Vector3d& point) {
    const Eigen::Vector3d p = frame.toFrame * (point - frame.pose.position.cast<double>());
    if (!(p.z() > 0)) {
        frame.behind = true;
        return;
    }
    ++frame.valid;
    frame.column.add(p.x() / p.z(), double(index % width_));
    frame.row.add(p.y() / p.z(), double(index / width_));
}

std::optional<Pinhole> PinholeFit::result() const {
    if (auto own = result(own_)) return own;
    return posed_ ? result(*posed_) : std::nullopt;
}

std::optional<Pinhole> PinholeFit::result(const Frame& frame) const {
    if (frame.behind || frame.valid < kMinPoints || width_ == 0 || height_ < 2) return std::nullopt;
    Pinhole p;
    p.width = width_;
    p.height = height_;
    p.pose = frame.pose;
    double columnRms = 0, rowRms = 0;
    const double n = double(frame.valid);
    if (!frame.column.solve(n, p.fx, p.cx, columnRms) || !frame.row.solve(n, p.fy, p.cy, rowRms))
        return std::nullopt;
    if (!(p.fx > 0 && p.fy > 0 && columnRms <= kMaxResidual && rowRms <= kMaxResidual))
        return std::nullopt;
    return p;
}

}  // namespace bde
