// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Reads a cloud in any format BDE knows (sniffed from the content) and says what it holds.
//   read_cloud FILE
#include <cstdio>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: read_cloud FILE\n");
        return 1;
    }
    try {
        bde::io::ReadReport report;
        const bde::PointCloud cloud = bde::io::readCloud(argv[1], {}, &report);
        std::printf("format: %s %s\n", bde::io::formatName(report.format).c_str(),
                    report.encoding.c_str());
        std::printf("points: %zu (%zu invalid dropped)\n", cloud.size(), report.invalidDropped);
        std::printf("fields:");
        for (const std::string& f : cloud.fieldNames()) std::printf(" %s", f.c_str());
        std::printf("\n");
        // Positions are floats relative to a double origin (zero unless georeferenced).
        const Eigen::AlignedBox3f box = cloud.bounds();
        const Eigen::Vector3d lo = cloud.origin + box.min().cast<double>();
        const Eigen::Vector3d hi = cloud.origin + box.max().cast<double>();
        std::printf("bounds: %g %g %g .. %g %g %g\n", lo.x(), lo.y(), lo.z(), hi.x(), hi.y(),
                    hi.z());
        for (const std::string& note : report.notes) std::printf("note: %s\n", note.c_str());
    } catch (const bde::Error& e) {  // one line naming the file and what was wrong
        std::fprintf(stderr, "read_cloud: %s\n", e.what());
        return 2;
    }
    return 0;
}
