// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/view/coloring.h"

#include <algorithm>
#include <cmath>

#include "bde/core/error.h"

namespace bde::view {

namespace {

struct ModeName {
    const char* name;
    ColorMode mode;
};
constexpr ModeName kModes[] = {
    {"auto", ColorMode::Auto},     {"rgb", ColorMode::Rgb},
    {"normal", ColorMode::Normal}, {"curvature", ColorMode::Curvature},
    {"height", ColorMode::Height}, {"intensity", ColorMode::Intensity},
    {"object", ColorMode::Object}, {"error", ColorMode::Error},
    {"solid", ColorMode::Solid},
};

// Distinct, light enough on a dark background (Tableau 10, reordered).
constexpr std::uint8_t kPalette[][3] = {{237, 201, 72},  {78, 121, 167},  {225, 87, 89},
                                        {89, 161, 79},   {242, 142, 43},  {176, 122, 161},
                                        {118, 183, 178}, {255, 157, 167}, {156, 117, 95}};

const char* kAxisNames[] = {"x", "y", "z"};

[[noreturn]] void missing(const std::string& name, const PointCloud& cloud, const std::string& what,
                          const std::string& hint) {
    std::string fields;
    for (const auto& f : cloud.fieldNames()) fields += (fields.empty() ? "" : " ") + f;
    throw UsageError(name + ": --color-by " + what + ": the cloud has no " + hint +
                     " (its fields: " + fields + ")");
}

std::vector<std::uint8_t> normalColors(const PointCloud& cloud) {
    std::vector<std::uint8_t> rgb(3 * cloud.size(), 128);
    for (std::size_t i = 0; i < 3 * cloud.size(); ++i) {
        const float v = cloud.normals[i];
        if (std::isfinite(v))
            rgb[i] = std::uint8_t(std::lround(std::clamp(0.5f * (v + 1.0f), 0.0f, 1.0f) * 255.0f));
    }
    return rgb;
}

}  // namespace

ColorBy parseColorBy(const std::string& text) {
    ColorBy by;
    if (text.rfind("field:", 0) == 0 && text.size() > 6) {
        by.mode = ColorMode::Field;
        by.field = text.substr(6);
        return by;
    }
    for (const auto& m : kModes)
        if (text == m.name) {
            by.mode = m.mode;
            return by;
        }
    throw UsageError(
        "--color-by: expected auto, rgb, normal, curvature, height, intensity, "
        "object, error, solid or field:NAME, found '" +
        text + "'");
}

std::string toString(const ColorBy& by) {
    if (by.mode == ColorMode::Field) return "field:" + by.field;
    for (const auto& m : kModes)
        if (by.mode == m.mode) return m.name;
    return "?";
}

void paletteColor(std::size_t k, std::uint8_t rgb[3]) {
    std::copy_n(kPalette[k % std::size(kPalette)], 3, rgb);
}

CloudColors colorsOf(const PointCloud& cloud, const ColorBy& by, std::size_t cloudIndex,
                     const std::vector<float>* errorDegrees, const std::string& name) {
    CloudColors c;
    paletteColor(cloudIndex, c.solid);
    const std::size_t n = cloud.size();
    switch (by.mode) {
        case ColorMode::Auto:
            if (cloud.hasColors()) c.rgb = cloud.colors.data();
            break;
        case ColorMode::Solid:
            break;
        case ColorMode::Rgb:
            if (!cloud.hasColors()) missing(name, cloud, "rgb", "colours");
            c.rgb = cloud.colors.data();
            break;
        case ColorMode::Normal:
            if (!cloud.hasNormals()) missing(name, cloud, "normal", "normals");
            c.ownedRgb = normalColors(cloud);
            c.rgb = c.ownedRgb.data();
            break;
        case ColorMode::Curvature:
            if (!cloud.hasCurvature()) missing(name, cloud, "curvature", "curvature field");
            c.scalars = cloud.curvature.data();
            c.title = "curvature";
            break;
        case ColorMode::Intensity:
            if (!cloud.hasIntensity()) missing(name, cloud, "intensity", "intensity field");
            c.scalars = cloud.intensity.data();
            c.title = "intensity";
            break;
        case ColorMode::Height:
            // Cloud coordinates: the georeferenced origin joins in double, then float.
            c.ownedScalars.resize(n);
            for (std::size_t i = 0; i < n; ++i)
                c.ownedScalars[i] =
                    float(cloud.origin[by.axis] + double(cloud.positions[3 * i + by.axis]));
            c.scalars = c.ownedScalars.data();
            c.title = std::string("height (") + kAxisNames[by.axis] + ")";
            break;
        case ColorMode::Object:
            c.ownedScalars.assign(n, 0.0f);
            for (std::size_t i = 0; i < n && cloud.hasObjectIndex(); ++i)
                c.ownedScalars[i] = float(cloud.objectIndex[i]);
            c.scalars = c.ownedScalars.data();
            c.categorical = true;
            c.title = "object";
            break;
        case ColorMode::Field: {
            auto it = std::find_if(cloud.extras.begin(), cloud.extras.end(),
                                   [&](const ExtraField& f) { return f.name == by.field; });
            if (it == cloud.extras.end())
                missing(name, cloud, "field:" + by.field, "extra field '" + by.field + "'");
            if (it->isDouble) {  // colours need no more than float's precision
                c.ownedScalars.assign(it->doubles.begin(), it->doubles.end());
                c.scalars = c.ownedScalars.data();
            } else {
                c.scalars = it->values.data();
            }
            c.title = by.field;
            break;
        }
        case ColorMode::Error:
            if (!errorDegrees) throw UsageError("--color-by error needs --compare REF");
            c.scalars = errorDegrees->data();
            c.title = "error (deg)";
            break;
    }
    return c;
}

std::vector<ColorBy> availableModes(const PointCloud& cloud, bool haveError) {
    std::vector<ColorBy> modes;
    auto add = [&](ColorMode m) {
        ColorBy by;
        by.mode = m;
        modes.push_back(by);
    };
    if (cloud.hasColors()) add(ColorMode::Rgb);
    add(ColorMode::Solid);
    if (cloud.hasNormals()) add(ColorMode::Normal);
    if (haveError) add(ColorMode::Error);
    if (cloud.hasCurvature()) add(ColorMode::Curvature);
    add(ColorMode::Height);
    if (cloud.hasIntensity()) add(ColorMode::Intensity);
    if (cloud.objects.size() > 1) add(ColorMode::Object);
    for (const auto& f : cloud.extras) {
        ColorBy by;
        by.mode = ColorMode::Field;
        by.field = f.name;
        modes.push_back(by);
    }
    return modes;
}

void scalarRange(const std::vector<const CloudColors*>& colors,
                 const std::vector<std::size_t>& counts, ColorMode mode, double& lo, double& hi) {
    std::vector<float> values;
    for (std::size_t k = 0; k < colors.size(); ++k) {
        if (!colors[k]->scalars) continue;
        // A sample of at most ~1M values is plenty for percentiles.
        const std::size_t step = std::max<std::size_t>(1, counts[k] / 1000000);
        for (std::size_t i = 0; i < counts[k]; i += step)
            if (std::isfinite(colors[k]->scalars[i])) values.push_back(colors[k]->scalars[i]);
    }
    auto percentile = [&](double f) {
        auto at = values.begin() + std::ptrdiff_t(f * double(values.size() - 1));
        std::nth_element(values.begin(), at, values.end());
        return double(*at);
    };
    if (mode == ColorMode::Object) {
        lo = 0;
        hi = values.empty() ? 1 : *std::max_element(values.begin(), values.end());
    } else if (values.empty()) {
        lo = 0;
        hi = 1;
    } else if (mode == ColorMode::Error) {
        lo = 0;
        hi = std::max(1.0, percentile(0.99));
    } else if (mode == ColorMode::Height) {
        lo = *std::min_element(values.begin(), values.end());
        hi = *std::max_element(values.begin(), values.end());
    } else {
        lo = percentile(0.01);
        hi = percentile(0.99);
    }
    if (!(hi > lo)) hi = lo + (lo == 0 ? 1.0 : std::abs(lo) * 1e-3);
}

}  // namespace bde::view
