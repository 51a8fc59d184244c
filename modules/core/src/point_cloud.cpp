// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/core/point_cloud.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "bde/core/error.h"

namespace bde {

void PointCloud::resize(std::size_t n) {
    positions.resize(3 * n, 0.0f);
    if (hasNormals()) normals.resize(3 * n, 0.0f);
    if (hasColors()) colors.resize(3 * n, 0);
    if (hasRadii()) radii.resize(n, 0.0f);
    if (hasCurvature()) curvature.resize(n, 0.0f);
    if (hasIntensity()) intensity.resize(n, 0.0f);
    if (hasObjectIndex()) objectIndex.resize(n, 0);
    for (auto& e : extras) {
        if (e.isDouble)
            e.doubles.resize(n, 0.0);
        else
            e.values.resize(n, 0.0f);
    }
}

void PointCloud::validate() const {
    const std::size_t n = size();
    auto expect = [](bool ok, const char* what) {
        if (!ok) throw InternalError(std::string("invalid PointCloud: ") + what);
    };
    expect(positions.size() % 3 == 0, "positions is not a multiple of 3 long");
    expect(normals.empty() || normals.size() == 3 * n, "normals length differs from 3N");
    expect(colors.empty() || colors.size() == 3 * n, "colors length differs from 3N");
    expect(radii.empty() || radii.size() == n, "radii length differs from N");
    expect(curvature.empty() || curvature.size() == n, "curvature length differs from N");
    expect(intensity.empty() || intensity.size() == n, "intensity length differs from N");
    expect(objectIndex.empty() || objectIndex.size() == n, "objectIndex length differs from N");
    for (const auto& e : extras) {
        expect(e.size() == n, "extra field length differs from N");
        expect(e.isDouble ? e.values.empty() : e.doubles.empty(), "extra field has both storages");
    }
    for (std::uint32_t k : objectIndex) expect(k < objects.size(), "object index out of range");
    expect(height >= 1, "height is 0");
    expect(height == 1 || std::size_t(width) * height == n, "width x height differs from N");
}

std::vector<std::string> PointCloud::fieldNames() const {
    std::vector<std::string> names = {"x", "y", "z"};
    if (hasNormals()) names.insert(names.end(), {"nx", "ny", "nz"});
    if (hasColors()) names.insert(names.end(), {"red", "green", "blue"});
    if (hasRadii()) names.push_back("radius");
    if (hasCurvature()) names.push_back("curvature");
    if (hasIntensity()) names.push_back("intensity");
    if (hasObjectIndex()) names.push_back("object");
    for (const auto& e : extras) names.push_back(e.name);
    return names;
}

Eigen::AlignedBox3f PointCloud::bounds() const {
    Eigen::AlignedBox3f box;  // starts empty
    for (std::size_t i = 0; i < size(); ++i)
        if (!isInvalidPoint(*this, i)) box.extend(position(i));
    return box;
}

std::optional<Pinhole> PointCloud::fitPinhole() const {
    if (!isOrganized()) return std::nullopt;
    PinholeFit fit(width, height, viewpoint);
    addToPinholeFit(*this, 0, fit);
    return fit.result();
}

void addToPinholeFit(const PointCloud& cloud, std::size_t firstIndex, PinholeFit& fit) {
    for (std::size_t i = 0; i < cloud.size(); ++i)
        fit.add(firstIndex + i, cloud.origin + cloud.position(i).cast<double>());
}

bool isInvalidPoint(const PointCloud& cloud, std::size_t i) {
    const float* p = cloud.positions.data() + 3 * i;
    return !(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]));
}

std::size_t countInvalid(const PointCloud& cloud) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) count += isInvalidPoint(cloud, i);
    return count;
}

namespace {
// Moves element i (of `stride` entries) to slot j; j <= i.
template <typename T>
void moveItem(std::vector<T>& v, std::size_t stride, std::size_t from, std::size_t to) {
    if (v.empty() || from == to) return;
    std::memmove(v.data() + stride * to, v.data() + stride * from, stride * sizeof(T));
}
template <typename T>
void shrink(std::vector<T>& v, std::size_t stride, std::size_t n) {
    if (!v.empty()) v.resize(stride * n);
}
}  // namespace

std::size_t removeInvalidPoints(PointCloud& cloud) {
    const std::size_t n = cloud.size();
    std::size_t kept = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (isInvalidPoint(cloud, i)) continue;
        moveItem(cloud.positions, 3, i, kept);
        moveItem(cloud.normals, 3, i, kept);
        moveItem(cloud.colors, 3, i, kept);
        moveItem(cloud.radii, 1, i, kept);
        moveItem(cloud.curvature, 1, i, kept);
        moveItem(cloud.intensity, 1, i, kept);
        moveItem(cloud.objectIndex, 1, i, kept);
        for (auto& e : cloud.extras) {
            moveItem(e.values, 1, i, kept);
            moveItem(e.doubles, 1, i, kept);
        }
        ++kept;
    }
    if (kept == n) return 0;
    shrink(cloud.positions, 3, kept);
    shrink(cloud.normals, 3, kept);
    shrink(cloud.colors, 3, kept);
    shrink(cloud.radii, 1, kept);
    shrink(cloud.curvature, 1, kept);
    shrink(cloud.intensity, 1, kept);
    shrink(cloud.objectIndex, 1, kept);
    for (auto& e : cloud.extras) {
        shrink(e.values, 1, kept);
        shrink(e.doubles, 1, kept);
    }
    cloud.width = static_cast<std::uint32_t>(kept);
    cloud.height = 1;
    return n - kept;
}

namespace {
// v's items `which` (of `stride` entries each), or nothing for an absent attribute.
template <typename T>
std::vector<T> selectItems(const std::vector<T>& v, std::size_t stride,
                           const std::vector<std::size_t>& which) {
    std::vector<T> out;
    if (v.empty()) return out;
    out.reserve(stride * which.size());
    for (std::size_t i : which)
        out.insert(out.end(), v.begin() + stride * i, v.begin() + stride * (i + 1));
    return out;
}
}  // namespace

PointCloud selectPoints(const PointCloud& cloud, const std::vector<std::size_t>& which) {
    PointCloud out;
    out.positions = selectItems(cloud.positions, 3, which);
    out.normals = selectItems(cloud.normals, 3, which);
    out.colors = selectItems(cloud.colors, 3, which);
    out.radii = selectItems(cloud.radii, 1, which);
    out.curvature = selectItems(cloud.curvature, 1, which);
    out.intensity = selectItems(cloud.intensity, 1, which);
    out.objectIndex = selectItems(cloud.objectIndex, 1, which);
    for (const ExtraField& e : cloud.extras)
        out.extras.push_back({e.name, selectItems(e.values, 1, which),
                              selectItems(e.doubles, 1, which), e.isDouble});
    out.origin = cloud.origin;
    out.grid = cloud.grid;
    out.objects = cloud.objects;
    out.viewpoint = cloud.viewpoint;
    out.pinhole = cloud.pinhole;
    out.width = static_cast<std::uint32_t>(which.size());
    out.height = 1;
    return out;
}

void copyPoint(const PointCloud& from, std::size_t i, PointCloud& to, std::size_t j) {
    const auto copy = [&](const auto& a, auto& b, std::size_t stride) {
        if (!a.empty()) std::copy_n(a.begin() + stride * i, stride, b.begin() + stride * j);
    };
    copy(from.positions, to.positions, 3);
    copy(from.normals, to.normals, 3);
    copy(from.colors, to.colors, 3);
    copy(from.radii, to.radii, 1);
    copy(from.curvature, to.curvature, 1);
    copy(from.intensity, to.intensity, 1);
    copy(from.objectIndex, to.objectIndex, 1);
    for (std::size_t e = 0; e < from.extras.size(); ++e) {
        copy(from.extras[e].values, to.extras[e].values, 1);
        copy(from.extras[e].doubles, to.extras[e].doubles, 1);
    }
}

void appendPoints(PointCloud& to, const PointCloud& from) {
    if (to.extras.size() != from.extras.size())
        throw InternalError("appendPoints: the clouds' extra fields differ");
    const auto append = [](auto& a, const auto& b) { a.insert(a.end(), b.begin(), b.end()); };
    append(to.positions, from.positions);
    append(to.normals, from.normals);
    append(to.colors, from.colors);
    append(to.radii, from.radii);
    append(to.curvature, from.curvature);
    append(to.intensity, from.intensity);
    append(to.objectIndex, from.objectIndex);
    for (std::size_t e = 0; e < from.extras.size(); ++e) {
        append(to.extras[e].values, from.extras[e].values);
        append(to.extras[e].doubles, from.extras[e].doubles);
    }
    to.width = static_cast<std::uint32_t>(to.size());
    to.height = 1;
}

float packRgbFloat(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    const std::uint32_t bits = (std::uint32_t(r) << 16) | (std::uint32_t(g) << 8) | b;
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

void unpackRgbFloat(float packed, std::uint8_t& r, std::uint8_t& g, std::uint8_t& b) {
    std::uint32_t bits;
    std::memcpy(&bits, &packed, sizeof bits);
    r = (bits >> 16) & 0xff;
    g = (bits >> 8) & 0xff;
    b = bits & 0xff;
}

}  // namespace bde
