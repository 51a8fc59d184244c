// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde-tile as a user runs it: a cloud split into tiles with halos, bde-normals on every
// tile, the cores merged back: byte for byte what bde-normals writes for the whole cloud
// (k-NN, radius and both; a scan with dropped points; double, georeferenced coordinates);
// the tiles cover every point once, in order; and what is refused.
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "bde/io/cloud_io.h"

#include "test_support.h"

namespace bde {
namespace {

using test::dataPath;
using test::run;
using test::TempDir;

const std::string kTile = test::toolPath("bde-tile");
const std::string kNormals = test::toolPath("bde-normals");

std::string bytesOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> tileFiles(const std::string& dir) {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".bde") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

// The original indices of a tile's points (bit 63: a halo point) from FILE.idx.
std::vector<std::uint64_t> tileIndex(const std::string& tile) {
    const std::string b = bytesOf(tile + ".idx");
    std::vector<std::uint64_t> out((b.size() - 16) / 8);
    for (std::size_t i = 0; i < out.size(); ++i)
        for (int k = 0; k < 8; ++k)
            out[i] |= std::uint64_t(std::uint8_t(b[16 + 8 * i + k])) << (8 * k);
    return out;
}

// Splits `in`, runs bde-normals `normals` on every tile in place, merges into `merged`;
// bde-normals `normals` on the whole of `in` into `whole`.
void tilePipeline(const TempDir& tmp, const std::string& in, const std::string& split,
                  const std::string& normals, const std::string& ext) {
    std::filesystem::remove_all(tmp.file("tiles"));
    auto r = run(kTile + " split " + in + " " + tmp.file("tiles") + " " + split + " -q");
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    const std::vector<std::string> tiles = tileFiles(tmp.file("tiles"));
    ASSERT_GT(tiles.size(), 3u);
    for (const std::string& t : tiles) {
        r = run(kNormals + " -q " + normals + " " + t + " " + t);
        ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    }
    r = run(kTile + " merge " + tmp.file("tiles") + " " + tmp.file("merged" + ext) + " -q");
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    r = run(kNormals + " -q " + normals + " " + in + " " + tmp.file("whole" + ext));
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
}

TEST(BdeTile, NormalsOfTheTilesMergedAreTheWholeCloudsByteForByte) {
    TempDir tmp;
    struct Case {
        std::string in, split, normals, ext;
    };
    const std::string table = dataPath("table_scene_mug_stereo_textured.pcd");
    for (const Case& c :
         {Case{dataPath("bun_zipper.ply"), "--size 0.05 --knn 16", "-k 16", ".ply"},
          Case{table, "--size 0.25 --knn 10", "-k 10", ".pcd"},
          Case{dataPath("bun_zipper.ply"), "--size 0.05 --radius 0.004", "--radius 0.004", ".bde"},
          Case{dataPath("bun_zipper.ply"), "--size 0.05 --knn 30 --radius 0.003",
               "-k 30 --radius 0.003 --weight-exponent 1", ".pcd"}}) {
        SCOPED_TRACE(c.in + " " + c.split + " / " + c.normals);
        tilePipeline(tmp, c.in, c.split, c.normals, c.ext);
        const std::string whole = bytesOf(tmp.file("whole" + c.ext));
        EXPECT_GT(whole.size(), 1000u);
        EXPECT_TRUE(bytesOf(tmp.file("merged" + c.ext)) == whole);
    }
}

TEST(BdeTile, GeoreferencedDoubleCoordinatesKeepTheirOriginAcrossTiles) {
    // A wavy patch 500 km east and 5000 km north: float positions relative to an origin.
    TempDir tmp;
    std::string xyz;
    char line[128];
    for (int i = 0; i < 120; ++i)
        for (int j = 0; j < 120; ++j) {
            std::snprintf(line, sizeof line, "%.3f %.3f %.3f\n", 512345.0 + 0.25 * i + 0.01 * j,
                          5432109.0 + 0.25 * j, 250.0 + std::sin(0.2 * i) * std::cos(0.15 * j));
            xyz += line;
        }
    test::writeText(tmp.file("geo.xyz"), xyz);
    tilePipeline(tmp, tmp.file("geo.xyz"), "--size 7 --knn 16", "-k 16", ".bde");
    const std::string whole = bytesOf(tmp.file("whole.bde"));
    EXPECT_NE(whole.find("origin"), std::string::npos);
    EXPECT_TRUE(bytesOf(tmp.file("merged.bde")) == whole);
}

TEST(BdeTile, TilesHoldEveryPointInOneCoreInOrderAndTheirNeighboursInTheHalo) {
    TempDir tmp;
    const std::string in = dataPath("bun_zipper.ply");
    auto r = run(kTile + " split " + in + " " + tmp.file("tiles") + " --size 0.03 --knn 16");
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_NE(r.stderrText.find("35947 points into"), std::string::npos) << r.stderrText;
    EXPECT_NE(r.stderrText.find("each tile's farthest 16th nearest neighbour"), std::string::npos)
        << r.stderrText;
    const PointCloud cloud = io::readCloud(in);
    std::vector<int> cores(cloud.size(), 0);
    std::size_t halo = 0;
    for (const std::string& t : tileFiles(tmp.file("tiles"))) {
        const std::vector<std::uint64_t> index = tileIndex(t);
        const PointCloud tile = io::readCloud(t);
        ASSERT_EQ(tile.size(), index.size()) << t;
        for (std::size_t i = 0; i < index.size(); ++i) {
            const std::uint64_t original = index[i] & ~(std::uint64_t(1) << 63);
            if (i > 0) {
                EXPECT_LT(index[i - 1] & ~(std::uint64_t(1) << 63), original) << t;
            }
            ASSERT_LT(original, cloud.size());
            for (int k = 0; k < 3; ++k)
                ASSERT_EQ(tile.positions[3 * i + k], cloud.positions[3 * original + k]);
            if (index[i] >> 63)
                ++halo;
            else
                ++cores[original];
        }
    }
    EXPECT_EQ(std::count(cores.begin(), cores.end(), 1), std::ptrdiff_t(cloud.size()));
    EXPECT_GT(halo, 0u);
}

TEST(BdeTile, WhatCannotBeMergedIsRefusedAndNothingIsWritten) {
    TempDir tmp;
    const std::string dir = tmp.file("tiles"), out = tmp.file("merged.ply");
    auto r = run(kTile + " split " + dataPath("bun_zipper.ply") + " " + dir +
                 " --size 0.04 --halo 0.005 -q");
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    const std::vector<std::string> tiles = tileFiles(dir);
    const auto refused = [&](const std::string& expected) {
        const auto m = run(kTile + " merge " + dir + " " + out);
        EXPECT_EQ(m.exitCode, 2) << m.stderrText;
        EXPECT_NE(m.stderrText.find(expected), std::string::npos) << m.stderrText;
        EXPECT_FALSE(std::filesystem::exists(out));
    };
    // A stage that lost a point of a tile.
    const std::string saved = bytesOf(tiles[1]);
    PointCloud shorter = io::readCloud(tiles[1]);
    shorter.resize(shorter.size() - 1);
    io::writeCloud(shorter, tiles[1]);
    refused(tiles[1] + ": has " + std::to_string(shorter.size()) + " points, its index " +
            std::to_string(shorter.size() + 1));
    test::writeText(tiles[1], saved);
    // A tile gone, and an index that is not one.
    std::filesystem::rename(tiles[2], tmp.file("away.bde"));
    refused(tiles[2]);
    std::filesystem::rename(tmp.file("away.bde"), tiles[2]);
    const std::string index = bytesOf(dir + "/tiles.txt");
    test::writeText(dir + "/tiles.txt", "bde-tile 1\npoints many\n");
    refused("tiles.txt: line 2: points: expected the number of points");
    // Counts nothing holds, refused before anything of their size is allocated.
    const auto withPoints = [&](const std::string& points) {
        std::string forged = index;
        const std::size_t at = forged.find("\npoints ") + 8;
        forged.replace(at, forged.find('\n', at) - at, points);
        test::writeText(dir + "/tiles.txt", forged);
    };
    withPoints("-1");
    refused("tiles.txt: line 4: points: expected the number of points");
    withPoints("1000000000000");
    refused("tiles.txt: points: declares 1000000000000 points, and its tiles' indices hold");
    test::writeText(dir + "/tiles.txt", index);
    // A point index cut short, and one that puts a point into two cores.
    const std::string idx = bytesOf(tiles[0] + ".idx");
    test::writeText(tiles[0] + ".idx", idx.substr(0, idx.size() - 3));
    refused(tiles[0] + ".idx: its count (");
    std::string twice = bytesOf(tiles[1] + ".idx");
    std::size_t core = 16;
    while (std::uint8_t(twice[core + 7]) & 0x80) core += 8;  // the first core point
    test::writeText(tiles[0] + ".idx", idx.substr(0, 16) + twice.substr(core, 8) + idx.substr(24));
    refused("is out of range or in two tiles' cores");
    test::writeText(tiles[0] + ".idx", idx);
    r = run(kTile + " merge " + dir + " " + out + " -q");
    EXPECT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_EQ(io::readCloud(out).size(), 35947u);
}

// A split that fails part way (here the last tile, whose object index PCD cannot hold)
// leaves the folder as it was: an earlier split's tiles and index, and nothing of its own.
TEST(BdeTile, AFailedSplitLeavesTheFolderAsItWas) {
    TempDir tmp;
    const std::string dir = tmp.file("t");
    ASSERT_EQ(
        run(kTile + " split " + dataPath("bunny.pcd") + " " + dir + " --size 0.05 --halo 0 -q")
            .exitCode,
        0);
    const std::vector<std::string> before = TempDir::entriesOf(dir);
    const std::string index = test::readText(dir + "/tiles.txt");
    std::string many = "2\nfields x y z\n";  // 65537 objects of one point along x
    constexpr int kObjects = 65537;
    for (int i = 0; i < kObjects; ++i)
        many += "object o" + std::to_string(i) + "\npoints 1\n" +
                std::to_string(double(i) / (kObjects - 1)) + " 0 0\n";
    test::writeText(tmp.file("many.bde"), many);
    const auto r =
        run(kTile + " split " + tmp.file("many.bde") + " " + dir + " --size 0.5 --halo 0 --to pcd");
    EXPECT_EQ(r.exitCode, 1) << r.stderrText;
    EXPECT_NE(r.stderrText.find("PCD keeps objects as an index only"), std::string::npos)
        << r.stderrText;
    EXPECT_EQ(TempDir::entriesOf(dir), before);
    EXPECT_EQ(test::readText(dir + "/tiles.txt"), index);
}

// A split that a signal ends (here SIGXFSZ, from a file size limit below a tile's size)
// leaves the folder as it was too: the staging folder goes with the process.
TEST(BdeTile, ASplitEndedByASignalLeavesTheFolderAsItWas) {
    TempDir tmp;
    const std::string dir = tmp.file("t");
    const std::string split = kTile + " split " + dataPath("table_scene_mug_stereo_textured.pcd") +
                              " " + dir + " --halo 0 -q --size ";
    ASSERT_EQ(run(split + "0.3").exitCode, 0);
    const std::vector<std::string> before = TempDir::entriesOf(dir);
    const std::string index = test::readText(dir + "/tiles.txt");
    // Through sh, whose exit status for a child killed by signal S is 128 + S.
    const auto r = run("ulimit -f 8; " + split + "0.2");
    EXPECT_EQ(r.exitCode, 128 + SIGXFSZ) << r.stderrText;
    EXPECT_EQ(TempDir::entriesOf(dir), before);
    EXPECT_EQ(test::readText(dir + "/tiles.txt"), index);
}

TEST(BdeTile, SplitNeedsOneNeighbourhoodOrAHaloAndASize) {
    TempDir tmp;
    const std::string split = kTile + " split " + dataPath("bunny.pcd") + " " + tmp.file("t");
    for (const auto& [args, expected] : std::vector<std::pair<std::string, std::string>>{
             {" --size 0.05", "expected the neighbourhood of the stage that follows"},
             {" --size 0 --halo 0.01", "--size: expected a tile side above 0"},
             {" --size 0.05 --halo -1", "--halo: expected a distance of 0 or more"},
             {" --knn 16", "--size is required"},
             {" --size 0.05 --knn 16 --halo 0.01", "--knn excludes --halo"},
             {" --size 0.05 --radius 0.01 --halo 0.01", "--radius excludes --halo"},
             {" --size 0.05 --radius 0", "--radius: expected a positive distance"},
             {" --size 0.05 --radius -1", "--radius: expected a positive distance"},
             {" --size 0.05 --radius nan", "--radius: expected a positive distance"},
             {" --size 1e-20 --halo 0.01",
              "--size 1e-20 makes 1.54e+19 x 1.47e+19 tiles: expected at most 10 million"}}) {
        const auto r = run(split + args);
        EXPECT_EQ(r.exitCode, 1) << args << ": " << r.stderrText;
        EXPECT_NE(r.stderrText.find(expected), std::string::npos) << args << ": " << r.stderrText;
        EXPECT_FALSE(std::filesystem::exists(tmp.file("t/tiles.txt"))) << args;
    }
    // A file where the folder should be: refused before the work, the file untouched.
    test::writeText(tmp.file("afile"), "mine");
    const auto r = run(kTile + " split " + dataPath("bunny.pcd") + " " + tmp.file("afile") +
                       " --size 0.05 --halo 0.01");
    EXPECT_EQ(r.exitCode, 1) << r.stderrText;
    EXPECT_EQ(r.stderrText, "bde-tile: error: DIR: " + tmp.file("afile") +
                                " is a file, expected a folder for the tiles\n");
    EXPECT_EQ(test::readText(tmp.file("afile")), "mine");
}

}  // namespace
}  // namespace bde
