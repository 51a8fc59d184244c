// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// One row of a PCD, PLY or BDE body into the bound arrays: ASCII tokens checked against
// their column's type and range, binary values read exactly in either byte order.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "columns.h"

namespace bde::io::detail {

namespace {

// The range of an integer column type (as long long).
long long integerMin(ScalarType type) {
    switch (type) {
        case ScalarType::Int8:
            return std::numeric_limits<std::int8_t>::min();
        case ScalarType::Int16:
            return std::numeric_limits<std::int16_t>::min();
        case ScalarType::Int32:
            return std::numeric_limits<std::int32_t>::min();
        default:
            return 0;
    }
}
long long integerMax(ScalarType type) {
    switch (type) {
        case ScalarType::Int8:
            return std::numeric_limits<std::int8_t>::max();
        case ScalarType::UInt8:
            return std::numeric_limits<std::uint8_t>::max();
        case ScalarType::Int16:
            return std::numeric_limits<std::int16_t>::max();
        case ScalarType::UInt16:
            return std::numeric_limits<std::uint16_t>::max();
        case ScalarType::Int32:
            return std::numeric_limits<std::int32_t>::max();
        default:
            return std::numeric_limits<std::uint32_t>::max();
    }
}

const char* integerTypeName(ScalarType type) {
    switch (type) {
        case ScalarType::Int8:
            return "an integer in [-128, 127]";
        case ScalarType::UInt8:
            return "an integer in [0, 255]";
        case ScalarType::Int16:
            return "an integer in [-32768, 32767]";
        case ScalarType::UInt16:
            return "an integer in [0, 65535]";
        case ScalarType::Int32:
            return "a 32-bit signed integer";
        default:
            return "a 32-bit unsigned integer";
    }
}

void storePacked(std::uint8_t* rgb, std::uint32_t bits) {
    rgb[0] = (bits >> 16) & 0xff;
    rgb[1] = (bits >> 8) & 0xff;
    rgb[2] = bits & 0xff;
}

std::string pointFieldName(std::size_t i, const Binding& b) {
    return "point " + std::to_string(i + 1) + ": " + *b.name;
}

// What a negative value of a colour channel or an object index is told.
std::string negativeValue(const Binding& b, long long v) {
    const char* what = b.kind == Binding::Kind::UInt ? "a non-negative object index"
                                                     : "a colour value of 0 or more";
    return std::string("expected ") + what + ", found " + std::to_string(v);
}

}  // namespace

void parseAsciiRow(TextScanner& text, const std::vector<Binding>& bindings, std::size_t i,
                   std::size_t first) {
    const auto pointField = [i, first](const Binding& b) { return pointFieldName(first + i, b); };
    for (const Binding& b : bindings) {
        if (b.kind == Binding::Kind::Skip) {
            double ignored;
            if (!text.tryNumber(ignored)) text.failExpected(pointField(b), "a number");
            continue;
        }
        if (b.kind == Binding::Kind::Double) {
            double d;
            if (!text.tryNumber(d)) text.failExpected(pointField(b), "a number");
            b.doubles[b.stride * i] = d;
            continue;
        }
        if (b.kind == Binding::Kind::PackedRgb) {
            // PCL writes a float "rgb" in ASCII as the integer of its bits (1.x) or as the
            // float itself (old files): accept both.
            long long bits;
            if (text.tryNumberIn(bits, 0LL, 0xffffffffLL)) {
                storePacked(b.bytes + 3 * i, static_cast<std::uint32_t>(bits));
            } else {
                float f;
                if (b.type != ScalarType::Float32 || !text.tryNumber(f))
                    text.failExpected(pointField(b), "a packed colour");
                std::uint32_t u;
                std::memcpy(&u, &f, 4);
                storePacked(b.bytes + 3 * i, u);
            }
            continue;
        }
        if (b.type == ScalarType::Float32 || b.type == ScalarType::Float64) {
            float v;
            if (b.type == ScalarType::Float32) {
                if (!text.tryNumber(v)) text.failExpected(pointField(b), "a number");
            } else {
                double d;
                if (!text.tryNumber(d)) text.failExpected(pointField(b), "a number");
                v = static_cast<float>(d);
                if (std::isfinite(d) && !std::isfinite(v)) text.fail(pointField(b), kBeyondFloat);
                b.rounded += static_cast<double>(v) != d && !std::isnan(d);
            }
            b.floats[b.stride * i] = v;
            continue;
        }
        long long v;
        if (!text.tryNumberIn(v, integerMin(b.type), integerMax(b.type)))
            text.failExpected(pointField(b), integerTypeName(b.type));
        // The value is read: a negative one is named, not the token after it.
        if (v < 0 && b.kind != Binding::Kind::Float) text.fail(pointField(b), negativeValue(b, v));
        switch (b.kind) {
            case Binding::Kind::Byte:
                b.bytes[b.stride * i] = static_cast<std::uint8_t>(v);
                break;
            case Binding::Kind::WideChannel:
                b.uints[b.stride * i] = static_cast<std::uint32_t>(v);
                break;
            case Binding::Kind::UInt:
                b.uints[i] = static_cast<std::uint32_t>(v);
                break;
            case Binding::Kind::Float:
                b.floats[b.stride * i] = static_cast<float>(v);
                b.rounded += static_cast<long long>(b.floats[b.stride * i]) != v;
                break;
            default:
                break;
        }
    }
}

namespace {

template <typename T>
T load(const unsigned char* p, bool bigEndian) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, p, sizeof(T));
    if (bigEndian) std::reverse(bytes, bytes + sizeof(T));
    T v;
    std::memcpy(&v, bytes, sizeof(T));
    return v;
}

// Reads an integer column's value exactly (no conversion through a float type).
long long loadInteger(const unsigned char* p, ScalarType type, bool be) {
    switch (type) {
        case ScalarType::Int8:
            return load<std::int8_t>(p, be);
        case ScalarType::UInt8:
            return load<std::uint8_t>(p, be);
        case ScalarType::Int16:
            return load<std::int16_t>(p, be);
        case ScalarType::UInt16:
            return load<std::uint16_t>(p, be);
        case ScalarType::Int32:
            return load<std::int32_t>(p, be);
        default:
            return load<std::uint32_t>(p, be);
    }
}

// Reads a scalar as double (exact for every type: no column is a 64-bit integer) or, for
// Float32, exactly as float.
double loadAsDouble(const unsigned char* p, ScalarType type, bool be) {
    if (type == ScalarType::Float32) return load<float>(p, be);
    if (type == ScalarType::Float64) return load<double>(p, be);
    return static_cast<double>(loadInteger(p, type, be));
}

// The value of a colour channel or object index at p, refused when negative.
std::uint32_t loadIndexOrChannel(const unsigned char* p, const Binding& b, bool be,
                                 const std::string& file, std::size_t point) {
    const long long v = loadInteger(p, b.type, be);
    if (v < 0)
        throw InputError(ErrorLocation{file, -1, -1, pointFieldName(point, b)},
                         negativeValue(b, v));
    return static_cast<std::uint32_t>(v);
}

}  // namespace

void decodeBinaryRow(const unsigned char* row, const std::vector<Binding>& bindings, std::size_t i,
                     bool bigEndian, const std::string& file, std::size_t first) {
    for (const Binding& b : bindings) {
        const unsigned char* p = row + b.offset;
        switch (b.kind) {
            case Binding::Kind::Float:
                if (b.type == ScalarType::Float32) {
                    b.floats[b.stride * i] = load<float>(p, bigEndian);
                } else {
                    const double d = loadAsDouble(p, b.type, bigEndian);
                    b.floats[b.stride * i] = static_cast<float>(d);
                    b.rounded += static_cast<double>(b.floats[b.stride * i]) != d && !std::isnan(d);
                    b.overflowed += std::isfinite(d) && !std::isfinite(b.floats[b.stride * i]);
                }
                break;
            case Binding::Kind::Byte:  // uchar, or char of 0 to 127
                b.bytes[b.stride * i] =
                    static_cast<std::uint8_t>(loadIndexOrChannel(p, b, bigEndian, file, first + i));
                break;
            case Binding::Kind::WideChannel:
                b.uints[b.stride * i] = loadIndexOrChannel(p, b, bigEndian, file, first + i);
                break;
            case Binding::Kind::PackedRgb:
                storePacked(b.bytes + 3 * i, load<std::uint32_t>(p, bigEndian));
                break;
            case Binding::Kind::UInt:
                b.uints[i] = loadIndexOrChannel(p, b, bigEndian, file, first + i);
                break;
            case Binding::Kind::Double:
                b.doubles[b.stride * i] = loadAsDouble(p, b.type, bigEndian);
                break;
            case Binding::Kind::Skip:
                break;
        }
    }
}

}  // namespace bde::io::detail
