// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What colour each point gets in bde-view: the colour modes, and per mode either direct
// 8-bit colours or one scalar per point with the range and title of its legend. No VTK
// here: the VTK scene (view.h) only maps these arrays, so the rules are testable alone.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bde/core/point_cloud.h"

namespace bde::view {

enum class ColorMode {
    Auto,       ///< rgb when the cloud has colours, else one solid colour per cloud
    Rgb,        ///< the cloud's own colours
    Normal,     ///< the unit normal as RGB: (n + 1) / 2
    Curvature,  ///< the curvature field (PCL's surface variation)
    Height,     ///< the coordinate along one axis
    Intensity,  ///< the intensity field
    Object,     ///< the object index, one colour per object
    Field,      ///< any extra scalar field, by name
    Error,      ///< degrees between the normals and a reference's (bde-normals --compare)
    Solid,      ///< one colour per cloud
};

/// A colour mode as the user gives it: "rgb", "normal", "curvature", "height",
/// "intensity", "object", "error", "solid", "auto" or "field:NAME".
struct ColorBy {
    ColorMode mode = ColorMode::Auto;
    std::string field;  ///< for Field
    int axis = 2;       ///< for Height: 0 x, 1 y, 2 z
};

/// Parses "--color-by" text; throws UsageError listing the modes.
ColorBy parseColorBy(const std::string& text);
/// The text form of a mode ("field:NAME" for fields).
std::string toString(const ColorBy& by);

/// The colours of one cloud in one mode. Exactly one of: `rgb` (3N bytes, or a pointer to
/// the cloud's own), `scalars` (N floats, or a pointer to the cloud's field; NaN: no
/// value, drawn grey), or neither (solid colour `solid`).
struct CloudColors {
    const std::uint8_t* rgb = nullptr;
    const float* scalars = nullptr;
    std::vector<std::uint8_t> ownedRgb;  ///< storage when rgb is computed
    std::vector<float> ownedScalars;     ///< storage when scalars are computed
    std::uint8_t solid[3] = {200, 200, 200};
    bool categorical = false;  ///< scalars are object indices (one colour each)
    std::string title;         ///< the legend's title for scalar modes
};

/// The colours of `cloud` (which must outlive the result) in mode `by`. `cloudIndex` picks
/// the solid colour of clouds without colours; `errorDegrees` (N, NaN where unmatched) is
/// used by ColorMode::Error. Throws UsageError when the cloud lacks what the mode needs,
/// naming `name` and the fields it has.
CloudColors colorsOf(const PointCloud& cloud, const ColorBy& by, std::size_t cloudIndex,
                     const std::vector<float>* errorDegrees, const std::string& name);

/// The colour modes that make sense for `cloud` (the cycle of the interactive `c` key).
std::vector<ColorBy> availableModes(const PointCloud& cloud, bool haveError);

/// The legend range of scalar values: [1st, 99th] percentile of the finite values (so one
/// outlier does not wash out the rest); for errors [0, max(1, 99th percentile)]; for
/// object indices [0, objects - 1]. lo < hi always.
void scalarRange(const std::vector<const CloudColors*>& colors,
                 const std::vector<std::size_t>& counts, ColorMode mode, double& lo, double& hi);

/// The distinct colour of cloud k when it has none of its own.
void paletteColor(std::size_t k, std::uint8_t rgb[3]);

}  // namespace bde::view
