// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The layout of ASPRS LAS files, versions 1.0-1.4 (the LAS 1.4 R15 specification): the
// public header's fields, the eleven point data record formats and the per-point fields
// BDE keeps as extra fields. Shared by las_read.cpp and las_write.cpp; private to
// modules/io.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace bde::io::detail::las {

/// Byte offsets of the public header block's fields (LAS 1.4 table 3; 1.0-1.2 stop at
/// kHeaderSize12, 1.3 adds the waveform start, 1.4 the extended counts).
namespace header {
inline constexpr std::size_t kSignature = 0;  // "LASF"
inline constexpr std::size_t kFileSourceId = 4, kGlobalEncoding = 6;
inline constexpr std::size_t kVersionMajor = 24, kVersionMinor = 25;
inline constexpr std::size_t kSystemId = 26, kSoftware = 58;  // 32 characters each
inline constexpr std::size_t kCreationDay = 90, kCreationYear = 92;
inline constexpr std::size_t kHeaderSize = 94, kPointOffset = 96, kVlrCount = 100;
inline constexpr std::size_t kPointFormat = 104, kRecordLength = 105;
inline constexpr std::size_t kLegacyCount = 107, kLegacyByReturn = 111;  // 5 x u32
inline constexpr std::size_t kScale = 131, kOffset = 155;                // 3 doubles each
inline constexpr std::size_t kMaxX = 179;  // max x, min x, max y, min y, max z, min z
inline constexpr std::size_t kWaveformStart = 227;
inline constexpr std::size_t kEvlrStart = 235, kEvlrCount = 243;
inline constexpr std::size_t kCount = 247, kByReturn = 255;  // u64, 15 x u64
}  // namespace header

inline constexpr std::size_t kHeaderSize12 = 227, kHeaderSize13 = 235, kHeaderSize14 = 375;
/// A variable length record's header: reserved u16, user id char[16], record id u16,
/// length after the header u16, description char[32].
inline constexpr std::size_t kVlrHeaderSize = 54;
/// One extra bytes descriptor (LAS 1.4 table 24), in the LASF_Spec record 4.
inline constexpr std::size_t kExtraBytesDescriptorSize = 192;
inline constexpr int kMaxPointFormat = 10;
/// Global encoding bits: GPS time is adjusted standard time (not week seconds); the
/// coordinate system is WKT (required for point formats 6-10).
inline constexpr std::uint16_t kAdjustedGpsTime = 1, kWktCrs = 16;
/// Seconds in a GPS week: week time never exceeds it, so larger time stamps are adjusted
/// standard GPS time (satellite seconds minus 1e9).
inline constexpr double kGpsWeekSeconds = 604800;

/// The standard record size of each point data format (before extra bytes).
inline constexpr std::array<std::size_t, 11> kRecordSize = {20, 28, 26, 34, 57, 63,
                                                            30, 36, 38, 59, 67};
/// Formats 6-10 (LAS 1.4): 4-bit return numbers, 8-bit classes, 16-bit scan angle.
inline bool isExtended(int format) { return format >= 6; }
inline bool hasGpsTime(int format) { return format != 0 && format != 2; }
inline bool hasRgb(int format) {
    return format == 2 || format == 3 || format == 5 || format == 7 || format == 8 || format == 10;
}
inline bool hasNir(int format) { return format == 8 || format == 10; }
inline bool hasWaveform(int format) {
    return format == 4 || format == 5 || format == 9 || format == 10;
}
/// Byte offsets in a record of the fields whose place depends on the format.
inline std::size_t gpsTimeOffset(int format) { return isExtended(format) ? 22 : 20; }
inline std::size_t rgbOffset(int format) { return isExtended(format) ? 30 : format == 2 ? 20 : 28; }
inline constexpr std::size_t kNirOffset = 36;  // formats 8 and 10

/// Scan angles of formats 6-10 are integers of 0.006 degrees; 0-5 store whole degrees.
inline constexpr double kScanAngleUnit = 0.006;

/// The per-point fields of LAS records that BDE keeps as extra fields (x y z, intensity
/// and RGB go to the cloud's own attributes), with laspy's names. scan_angle is in
/// degrees in every format.
enum class Field : std::uint8_t {
    ReturnNumber,
    NumberOfReturns,
    ScanDirectionFlag,
    EdgeOfFlightLine,
    Classification,
    Synthetic,
    KeyPoint,
    Withheld,
    Overlap,         // formats 6-10
    ScannerChannel,  // formats 6-10
    ScanAngle,
    UserData,
    PointSourceId,
    GpsTime,  // a double extra field
    Nir,      // formats 8 and 10
};
inline constexpr std::size_t kFieldCount = 15;

/// A field's name and the range of values each family of formats holds (formats 0-5,
/// "legacy", and 6-10, "extended"); a maximum of 0 means the family has no such field.
struct FieldInfo {
    const char* name;
    double legacyMax, extendedMax;
    double legacyMin = 0, extendedMin = 0;  ///< negative for the scan angle only
    double max(int format) const { return isExtended(format) ? extendedMax : legacyMax; }
    double min(int format) const { return isExtended(format) ? extendedMin : legacyMin; }
};

inline const FieldInfo& info(Field f) {
    static const FieldInfo table[kFieldCount] = {
        {"return_number", 7, 15},
        {"number_of_returns", 7, 15},
        {"scan_direction_flag", 1, 1},
        {"edge_of_flight_line", 1, 1},
        {"classification", 31, 255},
        {"synthetic", 1, 1},
        {"key_point", 1, 1},
        {"withheld", 1, 1},
        {"overlap", 0, 1},
        {"scanner_channel", 0, 3},
        {"scan_angle", 127, 32767 * kScanAngleUnit, -128, -32768 * kScanAngleUnit},
        {"user_data", 255, 255},
        {"point_source_id", 65535, 65535},
        {"gps_time", 0, 0},  // any double
        {"nir", 0, 65535},
    };
    return table[std::size_t(f)];
}

/// Whether point format `format` has field f.
inline bool formatHas(int format, Field f) {
    switch (f) {
        case Field::Overlap:
        case Field::ScannerChannel:
            return isExtended(format);
        case Field::GpsTime:
            return hasGpsTime(format);
        case Field::Nir:
            return hasNir(format);
        default:
            return true;
    }
}

template <typename T>
T load(const char* p) {
    T v;
    std::memcpy(&v, p, sizeof(T));  // LAS is little endian, as the host (cloud_io.cpp)
    return v;
}

}  // namespace bde::io::detail::las
