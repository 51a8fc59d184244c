// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Every format and payload encoding BDE writes, for tests that go through all of them.

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "bde/io/cloud_io.h"

namespace bde::test {

struct FormatEncoding {
    io::Format format;
    io::Encoding encoding;
    std::string name() const {
        static const char* const kEncodings[] = {"ascii", "binary", "binary_compressed"};
        return io::formatName(format) + " " + kEncodings[int(encoding)];
    }
};

/// A parameterised test's name for one combination ("pcd_binary_compressed").
inline std::string testNameOf(const FormatEncoding& fe) {
    std::string name = fe.name();
    std::replace(name.begin(), name.end(), ' ', '_');
    return name;
}

/// All writable combinations; XYZ (positions and normals only) is left out unless asked.
inline std::vector<FormatEncoding> allEncodings(bool withXyz = false) {
    using io::Encoding;
    using io::Format;
    std::vector<FormatEncoding> all = {
        {Format::Bde, Encoding::Ascii},  {Format::Pcd, Encoding::Ascii},
        {Format::Pcd, Encoding::Binary}, {Format::Pcd, Encoding::BinaryCompressed},
        {Format::Ply, Encoding::Ascii},  {Format::Ply, Encoding::Binary}};
    if (withXyz) all.push_back({Format::Xyz, Encoding::Ascii});
    return all;
}

}  // namespace bde::test
