// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "tiles.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <vector>

#include "bde/core/error.h"
#include "bde/io/atomic_output.h"
#include "bde/io/file_util.h"
#include "bde/kdtree/point_tree.h"

namespace bde::tool {
namespace {

constexpr char kIndexMagic[8] = {'B', 'D', 'E', 'T', 'I', 'D', 'X', '1'};
constexpr std::uint64_t kHaloBit = std::uint64_t(1) << 63;
constexpr const char* kIndexName = "tiles.txt";

// One tile while splitting: its column and the points it takes, in original order.
struct TileMembers {
    std::vector<std::size_t> points;
    std::vector<std::uint64_t> index;  // original index | kHaloBit for halo points
    std::size_t core = 0;
};

// The x y grid of square tiles over the cloud's extent.
struct Grid {
    double x0 = 0, y0 = 0, size = 1;
    long nx = 1, ny = 1;
    long column(double v, double origin, long n) const {
        return std::clamp(long(std::floor((v - origin) / size)), 0L, n - 1);
    }
};

Grid gridOver(const PointCloud& cloud, double size) {
    Grid g;
    if (cloud.empty()) return g;
    const Eigen::AlignedBox3f box = cloud.bounds();
    g.x0 = box.min().x();
    g.y0 = box.min().y();
    g.size = size;
    // Counted in double first: a tiny size would overflow a long.
    const double nx = std::floor((double(box.max().x()) - g.x0) / size) + 1;
    const double ny = std::floor((double(box.max().y()) - g.y0) / size) + 1;
    if (!(nx * ny <= 1e7)) {
        char text[160];
        std::snprintf(text, sizeof text,
                      "--size %g makes %.3g x %.3g tiles: expected at most 10 million", size, nx,
                      ny);
        throw UsageError(text);
    }
    g.nx = long(nx);
    g.ny = long(ny);
    return g;
}

// Each tile's halo: the farthest reach of its core points (or `halo` for every tile).
std::vector<double> tileHalos(const PointCloud& cloud, const Grid& g, const SplitOptions& o) {
    std::vector<double> halos(std::size_t(g.nx * g.ny), o.reach.empty() ? o.halo : 0.0);
    if (o.reach.empty()) return halos;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const long cx = g.column(cloud.positions[3 * i], g.x0, g.nx),
                   cy = g.column(cloud.positions[3 * i + 1], g.y0, g.ny);
        double& h = halos[std::size_t(cy * g.nx + cx)];
        h = std::max(h, double(o.reach[i]));
    }
    return halos;
}

// How far (x, y) lies outside tile (tx, ty)'s square, along the farther axis.
double outside(const Grid& g, long tx, long ty, double x, double y) {
    const double x0 = g.x0 + double(tx) * g.size, y0 = g.y0 + double(ty) * g.size;
    return std::max({x0 - x, x - (x0 + g.size), y0 - y, y - (y0 + g.size), 0.0});
}

// Every point into its core tile and the halo of every tile it lies within the halo of.
std::vector<TileMembers> assignPoints(const PointCloud& cloud, const Grid& g,
                                      const std::vector<double>& halos) {
    const double widest = *std::max_element(halos.begin(), halos.end());
    std::vector<TileMembers> tiles(std::size_t(g.nx * g.ny));
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const double x = cloud.positions[3 * i], y = cloud.positions[3 * i + 1];
        const long cx = g.column(x, g.x0, g.nx), cy = g.column(y, g.y0, g.ny);
        for (long ty = g.column(y - widest, g.y0, g.ny); ty <= g.column(y + widest, g.y0, g.ny);
             ++ty)
            for (long tx = g.column(x - widest, g.x0, g.nx); tx <= g.column(x + widest, g.x0, g.nx);
                 ++tx) {
                const std::size_t k = std::size_t(ty * g.nx + tx);
                const bool core = tx == cx && ty == cy;
                if (!core && outside(g, tx, ty, x, y) > halos[k]) continue;
                TileMembers& t = tiles[k];
                t.points.push_back(i);
                t.index.push_back(core ? i : (i | kHaloBit));
                t.core += core;
            }
    }
    return tiles;
}

void appendU64(std::string& out, std::uint64_t v) {
    for (int b = 0; b < 8; ++b) out.push_back(char((v >> (8 * b)) & 0xff));
}

std::uint64_t readU64(std::string_view bytes, std::size_t at) {
    std::uint64_t v = 0;
    for (int b = 0; b < 8; ++b) v |= std::uint64_t(std::uint8_t(bytes[at + b])) << (8 * b);
    return v;
}

void writeTileIndex(const std::string& path, const std::vector<std::uint64_t>& index) {
    std::string out(kIndexMagic, sizeof kIndexMagic);
    appendU64(out, index.size());
    for (std::uint64_t v : index) appendU64(out, v);
    io::writeFileAtomically(path, out);
}

std::vector<std::uint64_t> readTileIndex(const std::string& path) {
    const io::FileBytes file = io::readFileOrStdin(path);
    const std::string_view b = file.view();
    if (b.size() < 16 || std::memcmp(b.data(), kIndexMagic, 8) != 0)
        throw InputError(inFile(path), "expected a bde-tile point index (BDETIDX1)");
    const std::uint64_t n = readU64(b, 8);
    if (n != (b.size() - 16) / 8 || (b.size() - 16) % 8)
        throw InputError(inFile(path), "its count (" + std::to_string(n) +
                                           ") disagrees with its size: truncated?");
    std::vector<std::uint64_t> index(n);
    for (std::size_t i = 0; i < n; ++i) index[i] = readU64(b, 16 + 8 * i);
    return index;
}

// The index file: what merge needs, one "key value" per line.
struct TileIndex {
    std::size_t points = 0;
    std::uint32_t width = 0, height = 1;  // the cloud's organized layout, if it had one
    std::vector<std::string> files;
};

std::string indexText(const PointCloud& cloud, const SplitOptions& o,
                      const std::vector<std::string>& files) {
    std::ostringstream s;
    s.precision(17);
    s << "# bde-tile index: the tiles of one cloud (bde-tile merge DIR OUT reads it)\n"
      << "bde-tile 1\nsource " << o.source << "\npoints " << cloud.size() << "\nlayout "
      << cloud.width << " " << cloud.height << "\nsize " << o.size << "\n";
    for (const std::string& f : files) s << "tile " << f << "\n";
    return s.str();
}

TileIndex readIndex(const std::string& path) {
    const io::FileBytes file = io::readFileOrStdin(path);
    std::istringstream in{std::string(file.view())};
    TileIndex index;
    std::string line;
    long number = 0;
    bool sawVersion = false;
    while (std::getline(in, line)) {
        ++number;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        std::string key;
        words >> key;
        const auto fail = [&](const std::string& what) {
            throw InputError(ErrorLocation{path, number, -1, key}, what);
        };
        if (key == "bde-tile") {
            int version = 0;
            if (!(words >> version) || version != 1) fail("expected version 1");
            sawVersion = true;
        } else if (key == "points") {
            long long points = -1;  // signed: "-1" must not wrap into a huge count
            if (!(words >> points) || points < 0) fail("expected the number of points");
            index.points = std::size_t(points);
        } else if (key == "layout") {
            if (!(words >> index.width >> index.height)) fail("expected width and height");
        } else if (key == "tile") {
            std::string name;
            if (!(words >> name) || name.find('/') != std::string::npos)
                fail("expected a tile's file name in the index's folder");
            index.files.push_back(name);
        } else if (key != "source" && key != "size") {
            fail("unknown keyword, expected bde-tile, source, points, layout, size, tile");
        }
    }
    if (!sawVersion) throw InputError(inFile(path), "not a bde-tile index: expected 'bde-tile 1'");
    return index;
}

// A fresh folder inside the tiles' folder that a split writes into, its files moved into
// place (the index last) only when all are written: a split that fails, or a signal that
// ends it, leaves the folder as it was, any earlier split's tiles included. Removed, with
// what is left in it, when destroyed or by the signal (io::TemporaryFolder).
class StagingFolder {
  public:
    explicit StagingFolder(const std::string& dir) : folder_(dir + "/.bde-tile-split.") {}
    std::string file(const std::string& name) const { return folder_.path() + "/" + name; }
    // Moves the named files into `dir`, in order.
    void moveInto(const std::string& dir, const std::vector<std::string>& names) const {
        for (const std::string& name : names) std::filesystem::rename(file(name), dir + "/" + name);
    }

  private:
    io::TemporaryFolder folder_;
};

}  // namespace

SplitReport splitCloud(const PointCloud& cloud, const std::string& dir, const SplitOptions& o) {
    if (!(o.size > 0) || !std::isfinite(o.size))
        throw UsageError("--size: expected a tile side above 0");
    if (!(o.halo >= 0) || !std::isfinite(o.halo))
        throw UsageError("--halo: expected a distance of 0 or more");
    SplitReport report;
    report.points = cloud.size();
    std::filesystem::create_directories(dir);
    const Grid grid = gridOver(cloud, o.size);
    if (!o.reach.empty() && o.reach.size() != cloud.size())
        throw InternalError("splitCloud: a reach per point expected");
    const std::vector<double> halos = tileHalos(cloud, grid, o);
    const std::vector<TileMembers> tiles =
        cloud.empty() ? std::vector<TileMembers>() : assignPoints(cloud, grid, halos);
    const std::string ext = "." + io::formatName(o.format);
    const StagingFolder staging(dir);
    std::vector<std::string> files, written;
    for (std::size_t t = 0; t < tiles.size(); ++t) {
        if (tiles[t].core == 0) continue;  // only halo: nothing of its own to compute
        const std::string name = "tile_" + std::to_string(long(t) % grid.nx) + "_" +
                                 std::to_string(long(t) / grid.nx) + ext;
        io::WriteOptions w;
        w.format = o.format;
        io::writeCloud(selectPoints(cloud, tiles[t].points), staging.file(name), w);
        writeTileIndex(staging.file(name + ".idx"), tiles[t].index);
        files.push_back(name);
        written.insert(written.end(), {name, name + ".idx"});
        report.haloPoints += tiles[t].points.size() - tiles[t].core;
        report.widestHalo = std::max(report.widestHalo, halos[t]);
    }
    report.tiles = files.size();
    io::writeFileAtomically(staging.file(kIndexName), indexText(cloud, o, files));
    written.push_back(kIndexName);  // last: a folder with an index is a whole split
    staging.moveInto(dir, written);
    return report;
}

std::vector<float> knnReach(const PointCloud& cloud, std::size_t k) {
    std::vector<float> reach(cloud.size(), 0.0f);
    if (k == 0 || cloud.empty()) return reach;
    const kdtree::PointTree tree = kdtree::buildPointTree(cloud.positions.data(), cloud.size());
    const std::vector<float> d2 =
        kdtree::farthestOfKNearest(tree, cloud.positions.data(), cloud.size(), k);
    // Enlarged so that rounding in the tiles' box test never leaves one out.
    for (std::size_t i = 0; i < cloud.size(); ++i)
        reach[i] = float(std::sqrt(double(d2[i])) * (1 + 1e-6) + 1e-9);
    return reach;
}

namespace {

// Every point is in exactly one tile's core; InputError naming the index otherwise.
void checkCores(const std::string& dir, const TileIndex& index, const std::string& indexPath) {
    // Before anything the size of the count is allocated: the tiles' point indices (their
    // files' sizes) must be able to hold it.
    std::uintmax_t entries = 0;
    for (const std::string& file : index.files) {
        std::error_code error;
        const std::uintmax_t size = std::filesystem::file_size(dir + "/" + file + ".idx", error);
        if (!error && size >= 16) entries += (size - 16) / 8;
    }
    if (index.points > entries)
        throw InputError(ErrorLocation{indexPath, -1, -1, "points"},
                         "declares " + std::to_string(index.points) + " points, and its tiles' " +
                             "indices hold " + std::to_string(entries) + ": expected at most that");
    std::vector<std::uint8_t> seen(index.points, 0);
    for (const std::string& file : index.files) {
        const std::string idx = dir + "/" + file + ".idx";
        for (const std::uint64_t m : readTileIndex(idx)) {
            if (m & kHaloBit) continue;
            if (m >= index.points || seen[m])
                throw InputError(inFile(idx), "point " + std::to_string(m) +
                                                  " is out of range or in two tiles' cores");
            seen[m] = 1;
        }
    }
    const auto missing = std::find(seen.begin(), seen.end(), 0);
    if (missing != seen.end())
        throw InputError(inFile(indexPath),
                         "no tile holds point " + std::to_string(missing - seen.begin()) +
                             " in its core: expected every tile the index names");
}

}  // namespace

// One tile in memory at a time: the merged cloud is allocated once (with the first
// tile's fields) and each tile's core points are copied to their places.
PointCloud mergeTiles(const std::string& dir) {
    const std::string indexPath = dir + "/" + kIndexName;
    const TileIndex index = readIndex(indexPath);
    checkCores(dir, index, indexPath);
    PointCloud merged;
    std::vector<std::string> fields;
    for (std::size_t t = 0; t < index.files.size(); ++t) {
        const std::string path = dir + "/" + index.files[t];
        const PointCloud tile = io::readCloud(path);
        const std::vector<std::uint64_t> members = readTileIndex(path + ".idx");
        if (tile.size() != members.size())
            throw InputError(inFile(path),
                             "has " + std::to_string(tile.size()) + " points, its index " +
                                 std::to_string(members.size()) +
                                 ": expected the stage to keep every point of the tile, in order");
        if (t == 0) {
            merged = selectPoints(tile, std::vector<std::size_t>(index.points, 0));
            fields = tile.fieldNames();
        } else if (tile.fieldNames() != fields) {
            throw InputError(inFile(path), "its fields differ from " + index.files[0] +
                                               "'s: expected every tile through the same stage");
        }
        for (std::size_t i = 0; i < members.size(); ++i)
            if (!(members[i] & kHaloBit)) copyPoint(tile, i, merged, members[i]);
    }
    if (std::size_t(index.width) * index.height == merged.size()) {
        merged.width = index.width;
        merged.height = index.height;
    }
    return merged;
}

}  // namespace bde::tool
