// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde-info: what a cloud file holds: points, fields, bounds, spacing, invalid points; read
// in one streamed pass, so that files larger than memory are described too.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <optional>

#include "bde/io/cloud_io.h"
#include "bde/io/cloud_stream.h"
#include "bde/kdtree/point_tree.h"
#include "bde/render/camera.h"

#include "camera_text.h"
#include "tool_main.h"

namespace {

constexpr const char* kTool = "bde-info";

struct Options {
    std::string input;
    std::string from;
    int threads = 0;  // --threads: the run's budget (set at parse)
    bool quiet = false;
    std::string progress;  // --progress: "" (not given), "true" (bars) or "lines"
};

// Mean and median distance from every valid point to its nearest other point, through
// the point tree (duplicates count as distance 0).
struct Spacing {
    double mean = 0, median = 0;
    std::size_t used = 0;  ///< points measured
};

Spacing spacingOf(const bde::PointCloud& cloud, const bde::Progress& progress) {
    if (progress) progress(0.0);
    const bde::kdtree::PointTree tree =
        bde::kdtree::buildPointTree(cloud.positions.data(), cloud.size());
    bde::ProgressMeter meter(bde::progressPart(progress, 0.15, 1), cloud.size());  // the tree: ~15%
    std::vector<float> nearest;
    nearest.reserve(tree.size());
    for (std::size_t i = 0; i < cloud.size() && tree.size() >= 2; ++i) {
        meter.reached(i);
        if (bde::isInvalidPoint(cloud, i)) continue;
        std::uint32_t idx[2];
        float d[2];
        if (bde::kdtree::knnSearch(tree, &cloud.positions[3 * i], 2, idx, d) == 2)
            nearest.push_back(std::sqrt(d[1]));  // d[0] is the point itself
    }
    meter.finish();
    Spacing s;
    s.used = nearest.size();
    if (nearest.empty()) return s;
    double sum = 0;
    for (float x : nearest) sum += x;
    s.mean = sum / double(nearest.size());
    std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
    s.median = nearest[nearest.size() / 2];
    return s;
}

// A coordinate as text: six digits (%g), or ten for a georeferenced cloud, whose
// coordinates need them to stay whole (4000387.25, not 4.00039e+06).
std::string coordinateText(const Eigen::Vector3d& origin, double v) {
    char text[32];
    std::snprintf(text, sizeof text, origin.isZero(0) ? "%g" : "%.10g", v);
    return text;
}

// The spacing is measured on the first kSpacingPoints points (file order: a scan's points
// are near their neighbours in it), so that bde-info's memory stays bounded.
constexpr std::size_t kSpacingPoints = std::size_t(1) << 22;

// What bde-info prints, gathered a chunk at a time (bde/io/cloud_stream.h): a file larger
// than memory is described in one pass.
class Description : public bde::io::ChunkConsumer {
  public:
    void begin(const bde::io::StreamInfo& info) override {
        info_ = info;
        points_ = 0;
        box_.setEmpty();
        sample_ = bde::PointCloud{};
        first_ = true;
    }
    void chunk(const bde::PointCloud& chunk) override {
        if (first_) {  // the file's fields, objects, origin, grid and viewpoint
            header_ = bde::selectPoints(chunk, {});
            fields_ = chunk.fieldNames();
            first_ = false;
        }
        points_ += chunk.size();
        box_.extend(chunk.bounds());
        const std::size_t room = kSpacingPoints - std::min(kSpacingPoints, sample_.size());
        const std::size_t take = std::min(room, chunk.size());
        sample_.positions.insert(sample_.positions.end(), chunk.positions.begin(),
                                 chunk.positions.begin() + 3 * take);
    }

    const bde::io::StreamInfo& info() const { return info_; }
    std::size_t points() const { return points_; }
    const Eigen::AlignedBox3f& box() const { return box_; }
    const bde::PointCloud& header() const { return header_; }
    const std::vector<std::string>& fields() const { return fields_; }
    const bde::PointCloud& sample() const { return sample_; }

  private:
    bde::io::StreamInfo info_;
    std::size_t points_ = 0;
    Eigen::AlignedBox3f box_;
    bde::PointCloud header_, sample_;
    std::vector<std::string> fields_;
    bool first_ = true;
};

// The centre and the camera bde-render would frame the cloud with (no <camera>), in cloud
// coordinates (the origin of a georeferenced cloud included).
void printSuggestedCamera(const Eigen::AlignedBox3f& b, const bde::PointCloud& scan) {
    const Eigen::Vector3d& origin = scan.origin;
    const Eigen::AlignedBox3f box((origin + b.min().cast<double>()).cast<float>(),
                                  (origin + b.max().cast<double>()).cast<float>());
    const int width = scan.pinhole ? int(scan.pinhole->width) : 640;
    const int height = scan.pinhole ? int(scan.pinhole->height) : 480;
    const bde::CameraDesc c = bde::render::frameCamera({}, box, width, height, &scan);
    const auto n = [&origin](double v) { return coordinateText(origin, v); };
    std::printf("centre:    %s %s %s\n", n(box.center().x()).c_str(), n(box.center().y()).c_str(),
                n(box.center().z()).c_str());
    std::printf(
        "camera:    p_x=\"%s\" p_y=\"%s\" p_z=\"%s\" d_x=\"%s\" d_y=\"%s\" d_z=\"%s\" "
        "up_x=\"%g\" up_y=\"%g\" up_z=\"%g\" %s (%d x %d; what bde-render frames without "
        "<camera>%s)\n",
        n(c.position.x()).c_str(), n(c.position.y()).c_str(), n(c.position.z()).c_str(),
        n(c.lookAt.x()).c_str(), n(c.lookAt.y()).c_str(), n(c.lookAt.z()).c_str(), c.up.x(),
        c.up.y(), c.up.z(), bde::tool::lensAttributes(c).c_str(), width, height,
        scan.pinhole ? ", from the sensor" : "");
}

// The depth camera an organized grid is the image of, if one is.
void printPinhole(const std::optional<bde::Pinhole>& p) {
    if (p)
        std::printf("pinhole:   fx %g fy %g, principal point %g %g (fitted to the %u x %u grid)\n",
                    p->fx, p->fy, p->cx, p->cy, p->width, p->height);
}

void printGeometry(const Description& d, const std::optional<bde::Pinhole>& pinhole) {
    bde::PointCloud h = d.header();
    h.pinhole = pinhole;
    if (!h.origin.isZero(0))
        std::printf("origin:    %.17g %.17g %.17g (positions are relative to it)\n", h.origin.x(),
                    h.origin.y(), h.origin.z());
    if (!h.grid.empty())
        std::printf("grid:      scale %.17g %.17g %.17g, offset %.17g %.17g %.17g\n",
                    h.grid.scale.x(), h.grid.scale.y(), h.grid.scale.z(), h.grid.offset.x(),
                    h.grid.offset.y(), h.grid.offset.z());
    const Eigen::AlignedBox3f& box = d.box();
    if (box.isEmpty()) return;
    const Eigen::Vector3d lo = h.origin + box.min().cast<double>();
    const Eigen::Vector3d hi = h.origin + box.max().cast<double>();
    const auto n = [&h](double v) { return coordinateText(h.origin, v); };
    std::printf("bounds:    [%s %s %s] .. [%s %s %s]\n", n(lo.x()).c_str(), n(lo.y()).c_str(),
                n(lo.z()).c_str(), n(hi.x()).c_str(), n(hi.y()).c_str(), n(hi.z()).c_str());
    std::printf("extent:    %g %g %g\n", box.sizes().x(), box.sizes().y(), box.sizes().z());
    printSuggestedCamera(box, h);
}

void run(const Options& o) {
    using namespace bde::io;
    const bde::tool::ProgressBars bars = bde::tool::progressBars(kTool, o.progress, o.quiet);
    ReadOptions r;
    if (!o.from.empty()) r.format = parseFormat(o.from);
    r.keepInvalid = true;  // count them, drop nothing
    r.progress = bars.phase("reading");
    Description d;
    const ReadReport report = streamCloud(o.input, r, d);
    const Spacing spacing = spacingOf(d.sample(), bars.phase("spacing"));
    std::string fields;
    for (const auto& f : d.fields()) fields += (fields.empty() ? "" : " ") + f;
    std::printf("file:      %s\n", o.input.c_str());
    std::printf("format:    %s %s\n", formatName(report.format).c_str(), report.encoding.c_str());
    std::printf("points:    %zu\n", d.points());
    if (d.info().height > 1) std::printf("organized: %u x %u\n", d.info().width, d.info().height);
    printPinhole(report.pinhole);
    std::printf("invalid:   %zu (NaN or Inf coordinates)\n", report.invalidKept);
    std::printf("fields:    %s\n", fields.c_str());
    if (!d.header().objects.empty()) {
        std::printf("objects:   %zu\n", d.header().objects.size());
        for (const auto& obj : d.header().objects) std::printf("  - %s\n", obj.name.c_str());
    }
    printGeometry(d, report.pinhole);
    if (spacing.used > 0)
        std::printf("spacing:   mean %g, median %g (nearest-neighbour distance of %zu points%s)\n",
                    spacing.mean, spacing.median, spacing.used,
                    d.points() > d.sample().size() ? ", the first in the file" : "");
    const auto& v = d.header().viewpoint;
    if (!v.isDefault())
        std::printf("viewpoint: %g %g %g, orientation %g %g %g %g (w x y z)\n", v.position.x(),
                    v.position.y(), v.position.z(), v.orientation.w(), v.orientation.x(),
                    v.orientation.y(), v.orientation.z());
    if (o.quiet) return;
    for (const auto& n : report.notes) std::printf("note:      %s\n", n.c_str());
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Describe a point cloud file: points, fields, bounds, spacing.", kTool};
    bde::tool::addVersionFlag(app, kTool);
    Options o;
    app.add_option("FILE", o.input, "cloud file, or - for stdin")->required();
    app.add_option("--from", o.from, "input format (default: sniffed)")
        ->check(CLI::IsMember(bde::io::formatNames()));
    bde::tool::addProgressFlag(app, o.progress);
    bde::tool::addThreadsOption(app, o.threads, "threads for every phase (0: all cores)");
    app.add_flag("-q,--quiet", o.quiet,
                 "leave out the notes (what the file held that BDE skipped) and progress bars");
    return bde::tool::runTool(kTool, app, argc, argv, [&] { run(o); });
}
