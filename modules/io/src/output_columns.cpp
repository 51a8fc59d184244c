// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The columns a cloud is written as in PCD, PLY and BDE, and its rows as shortest
// round-trip text or binary values.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

#include "columns.h"

namespace bde::io::detail {

namespace {

// Whether the reader of `naming`'s format would bind an extra field called `name` (written
// as float) to an attribute: BDE v2 fixes each attribute name's type (red, green, blue are
// bytes; object and rgb are refused), PCD and PLY go by the column's type.
bool readBackAsAttribute(const std::string& name, Naming naming) {
    if (naming == Naming::Bde) return namesAttribute(name);
    return readsAsAttribute(Column{name, ScalarType::Float32, 0});
}

// The name an extra field is written under: its own, or "<name>_value" (then
// "<name>_value_value", ...) when that would read back as an attribute or is taken.
std::string extraName(const ExtraField& e, const PointCloud& cloud, Naming naming,
                      std::vector<std::string>& notes) {
    if (!readBackAsAttribute(e.name, naming)) return e.name;
    auto taken = [&](const std::string& n) {
        return std::any_of(cloud.extras.begin(), cloud.extras.end(),
                           [&](const ExtraField& x) { return x.name == n; });
    };
    std::string name = e.name + "_value";
    while (taken(name)) name += "_value";
    notes.push_back("extra field '" + e.name + "' written as '" + name + "' ('" + e.name +
                    "' would read back as an attribute, not as this field's values)");
    return name;
}

}  // namespace

void checkObjectIndexWritable(const PointCloud& cloud, const char* format) {
    if (!cloud.hasObjectIndex()) return;
    const std::uint32_t most =
        *std::max_element(cloud.objectIndex.begin(), cloud.objectIndex.end());
    if (most > maxObjectIndex(cloud.size()))
        throw UsageError(std::string(format) + " keeps objects as an index only, read back up to " +
                         std::to_string(maxObjectIndex(cloud.size())) + " for " +
                         std::to_string(cloud.size()) + " points; this cloud uses index " +
                         std::to_string(most) + ": write BDE, which keeps every object");
}

std::vector<OutputColumn> outputColumns(const PointCloud& cloud, Naming naming,
                                        std::vector<std::string>& notes, bool absolute) {
    using S = OutputColumn::Source;
    const bool pcd = naming == Naming::Pcd;
    std::vector<OutputColumn> out;
    auto add = [&](std::string name, ScalarType type, S source, const float* f,
                   const std::uint8_t* b, const std::uint32_t* u, std::size_t stride) {
        out.push_back(OutputColumn{std::move(name), type, source, f, b, u, stride});
    };
    const char* axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
        if (cloud.origin.isZero(0) || !absolute) {
            add(axes[k], ScalarType::Float32, S::Float, cloud.positions.data() + k, nullptr,
                nullptr, 3);
        } else {  // a georeferenced cloud: absolute coordinates, in double
            add(axes[k], ScalarType::Float64, S::Position, cloud.positions.data() + k, nullptr,
                nullptr, 3);
            out.back().axis = k;
            out.back().origin = cloud.origin[k];
        }
    }
    if (cloud.hasNormals())
        for (int k = 0; k < 3; ++k)
            add(std::string(pcd ? "normal_" : "n") + axes[k], ScalarType::Float32, S::Float,
                cloud.normals.data() + k, nullptr, nullptr, 3);
    if (cloud.hasColors()) {
        if (pcd) {
            add("rgb", ScalarType::Float32, S::PackedRgb, nullptr, cloud.colors.data(), nullptr, 3);
        } else {
            const char* channels[3] = {"red", "green", "blue"};
            for (int k = 0; k < 3; ++k)
                add(channels[k], ScalarType::UInt8, S::Byte, nullptr, cloud.colors.data() + k,
                    nullptr, 3);
        }
    }
    if (cloud.hasRadii())
        add("radius", ScalarType::Float32, S::Float, cloud.radii.data(), nullptr, nullptr, 1);
    if (cloud.hasCurvature())
        add("curvature", ScalarType::Float32, S::Float, cloud.curvature.data(), nullptr, nullptr,
            1);
    if (cloud.hasIntensity())
        add("intensity", ScalarType::Float32, S::Float, cloud.intensity.data(), nullptr, nullptr,
            1);
    if (cloud.hasObjectIndex())
        add("object", ScalarType::UInt32, S::UInt, nullptr, nullptr, cloud.objectIndex.data(), 1);
    for (const auto& e : cloud.extras) {
        if (e.isDouble) {
            add(extraName(e, cloud, naming, notes), ScalarType::Float64, S::Double, nullptr,
                nullptr, nullptr, 1);
            out.back().doubles = e.doubles.data();
        } else {
            add(extraName(e, cloud, naming, notes), ScalarType::Float32, S::Float, e.values.data(),
                nullptr, nullptr, 1);
        }
    }
    return out;
}

namespace {
std::uint32_t packedBits(const OutputColumn& c, std::size_t i) {
    const std::uint8_t* rgb = c.bytes + 3 * i;
    return (std::uint32_t(rgb[0]) << 16) | (std::uint32_t(rgb[1]) << 8) | rgb[2];
}

template <typename T>
void appendText(std::string& out, T value) {
    char buf[64];
    auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
    (void)ec;  // 64 characters hold any float or integer
    out.append(buf, ptr);
}
}  // namespace

void appendFloatText(std::string& out, float value) {
    // std::to_chars writes the shortest text that reads back to the same float; NaN and
    // infinities come out as "nan", "inf" and "-inf", which the readers accept.
    if (std::isnan(value)) {
        out += "nan";
        return;
    }
    appendText(out, value);
}

void appendDoubleText(std::string& out, double value) {
    if (std::isnan(value)) {  // "nan" whatever its sign bit, as appendFloatText
        out += "nan";
        return;
    }
    // Whole numbers as integers (an offset of 500000, not 5e+05), -0 keeping its sign.
    if (value == std::trunc(value) && std::abs(value) < 1e15 &&
        !(value == 0 && std::signbit(value))) {
        appendText(out, static_cast<long long>(value));
        return;
    }
    appendText(out, value);
}

void appendAsciiValue(std::string& out, const OutputColumn& c, std::size_t i) {
    using S = OutputColumn::Source;
    switch (c.source) {
        case S::Float:
            appendFloatText(out, c.floats[c.stride * i]);
            break;
        case S::Byte:
            appendText(out, unsigned(c.bytes[c.stride * i]));
            break;
        case S::PackedRgb:
            appendText(out, packedBits(c, i));
            break;
        case S::UInt:
            appendText(out, c.uints[i]);
            break;
        case S::Position:
            appendText(out, c.origin + double(c.floats[c.stride * i]));
            break;
        case S::Double:
            appendDoubleText(out, c.doubles[c.stride * i]);
            break;
    }
}

void appendBinaryValue(std::string& out, const OutputColumn& c, std::size_t i) {
    using S = OutputColumn::Source;
    char bytes[4];
    switch (c.source) {
        case S::Float:
            std::memcpy(bytes, &c.floats[c.stride * i], 4);
            break;
        case S::Byte:
            out.push_back(static_cast<char>(c.bytes[c.stride * i]));
            return;
        case S::PackedRgb: {
            std::uint32_t bits = packedBits(c, i);
            std::memcpy(bytes, &bits, 4);
            break;
        }
        case S::UInt:
            std::memcpy(bytes, &c.uints[i], 4);
            break;
        case S::Position:
        case S::Double: {
            const double v = c.source == S::Double ? c.doubles[c.stride * i]
                                                   : c.origin + double(c.floats[c.stride * i]);
            char wide[8];
            std::memcpy(wide, &v, 8);
            out.append(wide, 8);
            return;
        }
    }
    out.append(bytes, 4);  // the host is little endian (checked in cloud_io.cpp)
}

void appendRows(const std::vector<OutputColumn>& columns, std::size_t n, bool binary,
                ByteSink& sink) {
    std::string& out = sink.buffer;
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t c = 0; c < columns.size(); ++c) {
            if (binary) {
                appendBinaryValue(out, columns[c], i);
            } else {
                if (c) out += ' ';
                appendAsciiValue(out, columns[c], i);
            }
        }
        if (!binary) out += '\n';
        sink.rowDone();
    }
}

void appendPointRows(const PointCloud& chunk, Naming naming, bool binary, ByteSink& sink) {
    std::vector<std::string> again;  // the header's notes, already given
    appendRows(outputColumns(chunk, naming, again), chunk.size(), binary, sink);
}

}  // namespace bde::io::detail
