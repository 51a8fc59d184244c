// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// XYZ text: one point per line, "x y z" or "x y z nx ny nz"; blank lines and lines
// starting with '#' are skipped. The first point line fixes the layout for the file.
#include <charconv>
#include <cmath>

#include "columns.h"
#include "formats.h"
#include "text_scanner.h"

namespace bde::io::detail {

PointCloud readXyz(std::string_view bytes, const std::string& name, ReadReport& report,
                   const Progress& progress) {
    report.encoding = "ascii";
    PointCloud cloud;
    TextScanner text(bytes, name);
    ProgressMeter meter(progress, bytes.size());
    text.reportTo(&meter);
    int columns = 0;           // 3 or 6, fixed by the first point line
    std::vector<double> wide;  // coordinates in double once a large one appears
    bool isWide = false;
    static const char* const kNames[6] = {"x", "y", "z", "nx", "ny", "nz"};
    std::size_t i = 0;
    for (;; ++i) {
        text.skipEmptyAndCommentLines();
        if (text.atEnd()) break;
        if (columns == 0) {
            TextScanner probe = text;
            int count = 0;
            while (!probe.atLineEnd()) {
                probe.token();
                ++count;
            }
            if (count != 3 && count != 6)
                text.fail("", "expected 3 values (x y z) or 6 (x y z nx ny nz) per line, found " +
                                  std::to_string(count));
            columns = count;
        }
        float v[6];
        double d[3];
        for (int k = 0; k < columns; ++k) {
            const bool ok = k < 3 ? text.tryFloatAndDouble(v[k], d[k]) : text.tryNumber(v[k]);
            if (!ok)
                text.failExpected("point " + std::to_string(i + 1) + ": " + kNames[k], "a number");
        }
        // Large (georeferenced) coordinates switch the cloud to doubles, kept relative to an
        // origin at the end; the points so far convert exactly.
        if (!isWide && (std::abs(d[0]) >= kLargeCoordinate || std::abs(d[1]) >= kLargeCoordinate ||
                        std::abs(d[2]) >= kLargeCoordinate)) {
            wide.assign(cloud.positions.begin(), cloud.positions.end());
            isWide = true;
        }
        if (isWide) wide.insert(wide.end(), d, d + 3);
        if (!text.atLineEnd())
            text.fail("point " + std::to_string(i + 1), "expected " + std::to_string(columns) +
                                                            " values, found more ('" +
                                                            std::string(text.peekToken()) + "')");
        text.nextLine();
        cloud.positions.insert(cloud.positions.end(), v, v + 3);
        if (columns == 6) cloud.normals.insert(cloud.normals.end(), v + 3, v + 6);
    }
    meter.finish();
    if (isWide) {
        cloud.positions.resize(wide.size());
        finishWidePositions(cloud, wide, name, report.notes);
    }
    cloud.width = static_cast<std::uint32_t>(cloud.size());
    return cloud;
}

void writeXyz(const PointCloud& cloud, ByteSink& sink, std::vector<std::string>& notes) {
    std::vector<std::string> lost;
    for (const std::string& f : cloud.fieldNames())
        if (f != "x" && f != "y" && f != "z" && f != "nx" && f != "ny" && f != "nz")
            lost.push_back(f);
    if (!lost.empty()) {
        std::string list;
        for (const auto& f : lost) list += (list.empty() ? "" : " ") + f;
        notes.push_back("xyz holds only positions and normals; not written: " + list);
    }
    std::string& out = sink.buffer;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        const float* p = cloud.positions.data() + 3 * i;
        for (int k = 0; k < 3; ++k) {
            if (k) out += ' ';
            if (cloud.origin.isZero(0)) {
                appendFloatText(out, p[k]);
            } else {  // absolute coordinates of a georeferenced cloud, in double
                char buf[32];
                auto [ptr, ec] =
                    std::to_chars(buf, buf + sizeof buf, cloud.origin[k] + double(p[k]));
                (void)ec;
                out.append(buf, ptr);
            }
        }
        if (cloud.hasNormals()) {
            const float* n = cloud.normals.data() + 3 * i;
            for (int k = 0; k < 3; ++k) {
                out += ' ';
                appendFloatText(out, n[k]);
            }
        }
        out += '\n';
        sink.rowDone();
    }
}

}  // namespace bde::io::detail
