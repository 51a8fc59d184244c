// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Helpers shared by the test suites: data paths, temporary folders, bitwise comparison of
// clouds, a seeded random cloud, and running a command with its exit code and output.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "bde/core/point_cloud.h"

#include "test_config.h"

namespace bde::test {

inline std::string dataPath(const std::string& name) {
    return std::string(BDE_TEST_DATA_DIR) + "/" + name;
}
inline std::string toolPath(const std::string& name) {
    return std::string(BDE_TEST_TOOLS_DIR) + "/" + name;
}

/// A fresh empty folder, removed with everything in it when the object goes away.
class TempDir {
  public:
    TempDir() {
        std::string pattern = (std::filesystem::temp_directory_path() / "bde-test-XXXXXX").string();
        if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
        path_ = pattern;
    }
    ~TempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    std::string file(const std::string& name) const { return (path_ / name).string(); }
    /// Names of the entries in the folder (hidden ones too), for "no leftovers" checks.
    std::vector<std::string> entries() const { return entriesOf(path_.string()); }
    /// The same for any folder.
    static std::vector<std::string> entriesOf(const std::string& folder) {
        std::vector<std::string> out;
        for (const auto& e : std::filesystem::directory_iterator(folder))
            out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }

  private:
    std::filesystem::path path_;
};

inline void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}
inline std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Byte-wise equality of two arrays (so NaN == NaN with the same bits, and -0 != 0).
template <typename T>
::testing::AssertionResult sameBits(const std::vector<T>& a, const std::vector<T>& b,
                                    const char* what) {
    if (a.size() != b.size())
        return ::testing::AssertionFailure()
               << what << ": sizes differ (" << a.size() << " vs " << b.size() << ")";
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::memcmp(&a[i], &b[i], sizeof(T)) != 0)
            return ::testing::AssertionFailure()
                   << what << ": element " << i << " differs (" << +a[i] << " vs " << +b[i] << ")";
    return ::testing::AssertionSuccess();
}

/// Per-point attributes compared bit for bit.
inline void expectSamePoints(const PointCloud& a, const PointCloud& b, bool extras = true) {
    EXPECT_TRUE(sameBits(a.positions, b.positions, "positions"));
    EXPECT_TRUE(sameBits(a.normals, b.normals, "normals"));
    EXPECT_TRUE(sameBits(a.colors, b.colors, "colors"));
    EXPECT_TRUE(sameBits(a.radii, b.radii, "radii"));
    EXPECT_TRUE(sameBits(a.curvature, b.curvature, "curvature"));
    EXPECT_TRUE(sameBits(a.intensity, b.intensity, "intensity"));
    if (!extras) return;
    ASSERT_EQ(a.extras.size(), b.extras.size());
    for (std::size_t e = 0; e < a.extras.size(); ++e) {
        EXPECT_EQ(a.extras[e].name, b.extras[e].name);
        EXPECT_EQ(a.extras[e].isDouble, b.extras[e].isDouble) << a.extras[e].name;
        EXPECT_TRUE(sameBits(a.extras[e].values, b.extras[e].values, a.extras[e].name.c_str()));
        EXPECT_TRUE(sameBits(a.extras[e].doubles, b.extras[e].doubles, a.extras[e].name.c_str()));
    }
}

/// A cloud with every attribute, filled from a seeded generator, including values that
/// stress text round trips: subnormals, -0, large and tiny magnitudes.
inline PointCloud randomCloud(std::size_t n, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::uniform_int_distribution<int> byte(0, 255);
    PointCloud c;
    c.positions.resize(3 * n);
    c.normals.resize(3 * n);
    c.colors.resize(3 * n);
    c.radii.resize(n);
    c.curvature.resize(n);
    c.intensity.resize(n);
    c.extras.push_back({"confidence", std::vector<float>(n)});
    // A scanner's time stamp (LAS gps_time, seconds): only a double keeps its microseconds.
    ExtraField& stamp = c.extras.emplace_back();
    stamp.name = "gps_time";
    stamp.isDouble = true;
    stamp.doubles.resize(n);
    const float specials[] = {0.0f,         -0.0f, 1e-40f,     -3.4e38f, 1.17549435e-38f,
                              123456789.0f, 0.1f,  1.0f / 3.0f};
    for (std::size_t i = 0; i < n; ++i) {
        for (int k = 0; k < 3; ++k) {
            c.positions[3 * i + k] = i < 8 && k == 0 ? specials[i] : u(rng) * 100.0f;
            c.normals[3 * i + k] = u(rng);
            c.colors[3 * i + k] = static_cast<std::uint8_t>(byte(rng));
        }
        c.radii[i] = std::abs(u(rng)) * 0.01f;
        c.curvature[i] = std::abs(u(rng)) * 1e-3f;
        c.intensity[i] = std::abs(u(rng)) * 4000.0f;
        c.extras[0].values[i] = u(rng);
        c.extras[1].doubles[i] = 1.3e9 + 1e-6 * double(i) + 1e-3 * u(rng);
    }
    c.width = static_cast<std::uint32_t>(n);
    return c;
}

/// Result of running a shell command.
struct CommandResult {
    int exitCode = -1;
    std::string stdoutText;
    std::string stderrText;
};

/// Runs `command` through /bin/sh with stderr captured to a file beside the output.
inline CommandResult run(const std::string& command) {
    TempDir tmp;
    std::string out = tmp.file("stdout"), err = tmp.file("stderr");
    std::string full = "(" + command + ") >" + out + " 2>" + err;
    int status = std::system(full.c_str());
    CommandResult r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.stdoutText = readText(out);
    r.stderrText = readText(err);
    return r;
}

}  // namespace bde::test
