// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// XYZ text: one point per line, "x y z" or "x y z nx ny nz"; blank lines and lines
// starting with '#' are skipped. The first point line fixes the layout for the file.
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>

#include "columns.h"
#include "formats.h"
#include "text_scanner.h"

namespace bde::io::detail {

namespace {

class XyzChunks final : public PointChunks {
  public:
    XyzChunks(std::string_view bytes, const std::string& name, const StreamDecisions& decisions,
              const Progress& progress)
        : bytes_(bytes),
          text_(bytes, name),
          decisions_(decisions),
          positions_(decisions.origin),
          // A restart knows where the first large coordinate is: from the start, every point
          // goes through double, as the whole read's do once it has seen that point.
          isWide_(decisions.origin.has_value()),
          meter_(progress, bytes.size()) {
        text_.reportTo(&meter_);
    }

    bool next(PointCloud& chunk, std::size_t most) override {
        chunk = PointCloud{};
        std::vector<double> wide;  // coordinates in double once a large one appears
        const std::size_t first = index_;
        for (std::size_t n = 0; n < most && readPoint(chunk, wide); ++n) ++index_;
        if (!positions_.apply(chunk, wide, first, text_.file())) {
            StreamDecisions d = decisions_;
            d.origin = positions_.origin();
            d.firstLargeXyz = firstLarge_;
            throw StreamRestart{d};
        }
        chunk.width = static_cast<std::uint32_t>(chunk.size());
        return chunk.size() > 0;
    }
    void finish(ReadReport& report) override {
        meter_.finish();
        positions_.finish(report.notes);
    }
    std::size_t consumed() const override { return text_.offset(); }
    std::size_t declaredPoints() override {
        if (lines_) return *lines_;
        std::size_t lines = 0, released = 0;
        TextScanner text(bytes_, "");
        for (text.skipEmptyAndCommentLines(); !text.atEnd(); text.skipEmptyAndCommentLines()) {
            ++lines;
            text.nextLine();
            if (release && text.offset() - released >= kReleaseEvery)
                release(released = text.offset());  // a pass ahead: keep memory flat
        }
        if (release) release(bytes_.size());
        lines_ = lines;
        return lines;
    }

  private:
    // Reads point index_ into `chunk` (and `wide`); false at the end of the file.
    bool readPoint(PointCloud& chunk, std::vector<double>& wide) {
        static const char* const kNames[6] = {"x", "y", "z", "nx", "ny", "nz"};
        text_.skipEmptyAndCommentLines();
        if (text_.atEnd()) return false;
        if (columns_ == 0) columns_ = countColumns();
        float v[6];
        double d[3];
        for (int k = 0; k < columns_; ++k) {
            const bool ok = k < 3 ? text_.tryFloatAndDouble(v[k], d[k]) : text_.tryNumber(v[k]);
            if (!ok)
                text_.failExpected("point " + std::to_string(index_ + 1) + ": " + kNames[k],
                                   "a number");
        }
        const bool large = std::abs(d[0]) >= kLargeCoordinate ||
                           std::abs(d[1]) >= kLargeCoordinate || std::abs(d[2]) >= kLargeCoordinate;
        if (large && firstLarge_ == kNone) firstLarge_ = index_;
        // Large (georeferenced) coordinates switch the cloud to doubles, kept relative to an
        // origin (WidePositions); the points before the first convert exactly.
        if (!isWide_ && large) {
            wide.assign(chunk.positions.begin(), chunk.positions.end());
            isWide_ = true;
        }
        if (isWide_) {
            if (index_ < decisions_.firstLargeXyz && decisions_.origin)
                for (int k = 0; k < 3; ++k) d[k] = v[k];  // as the whole read converts them
            wide.insert(wide.end(), d, d + 3);
        }
        if (!text_.atLineEnd())
            text_.fail("point " + std::to_string(index_ + 1),
                       "expected " + std::to_string(columns_) + " values, found more ('" +
                           std::string(text_.peekToken()) + "')");
        text_.nextLine();
        chunk.positions.insert(chunk.positions.end(), v, v + 3);
        if (columns_ == 6) chunk.normals.insert(chunk.normals.end(), v + 3, v + 6);
        return true;
    }
    // 3 or 6, from the first point line.
    int countColumns() {
        TextScanner probe = text_;
        int count = 0;
        while (!probe.atLineEnd()) {
            probe.token();
            ++count;
        }
        if (count != 3 && count != 6)
            text_.fail("", "expected 3 values (x y z) or 6 (x y z nx ny nz) per line, found " +
                               std::to_string(count));
        return count;
    }

    static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
    static constexpr std::size_t kReleaseEvery = std::size_t(64) << 20;  // bytes
    std::optional<std::size_t> lines_;  // declaredPoints, once counted
    std::string_view bytes_;
    TextScanner text_;
    StreamDecisions decisions_;
    WidePositions positions_;
    bool isWide_;
    int columns_ = 0;  // 3 or 6, fixed by the first point line
    std::size_t index_ = 0, firstLarge_ = kNone;
    ProgressMeter meter_;
};

}  // namespace

std::unique_ptr<PointChunks> xyzChunks(std::string_view bytes, const std::string& name,
                                       ReadReport& report, const StreamDecisions& decisions,
                                       const Progress& progress) {
    report.encoding = "ascii";
    return std::make_unique<XyzChunks>(bytes, name, decisions, progress);
}

PointCloud readXyz(std::string_view bytes, const std::string& name, ReadReport& report,
                   const Progress& progress) {
    return readAllChunks(*xyzChunks(bytes, name, report, {}, progress), report);
}

namespace {

// XYZ has no header: the rows as they come, positions absolute.
class XyzRowWriter final : public RowWriter {
  public:
    std::string header(const PointCloud& prototype, const CloudSummary&,
                       std::vector<std::string>& notes) override {
        std::string lost;
        for (const std::string& f : prototype.fieldNames())
            if (f != "x" && f != "y" && f != "z" && f != "nx" && f != "ny" && f != "nz")
                lost += (lost.empty() ? "" : " ") + f;
        if (!lost.empty())
            notes.push_back("xyz holds only positions and normals; not written: " + lost);
        return {};
    }

    void rows(const PointCloud& cloud, ByteSink& sink) override {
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
};

}  // namespace

std::unique_ptr<RowWriter> xyzRowWriter() { return std::make_unique<XyzRowWriter>(); }

void writeXyz(const PointCloud& cloud, ByteSink& sink, std::vector<std::string>& notes) {
    XyzRowWriter writer;
    writeAllRows(writer, cloud, sink, notes);
}

}  // namespace bde::io::detail
