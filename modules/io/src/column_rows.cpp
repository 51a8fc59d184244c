// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The point rows of a body as chunks (ColumnRows), double coordinates made float
// positions by the one origin rule (WidePositions), and the chunk loop of the PCD and
// PLY readers (nextColumnChunk).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "columns.h"

namespace bde::io::detail {

bool WidePositions::apply(PointCloud& chunk, std::vector<double>& wide, std::size_t first,
                          const std::string& file) {
    const std::size_t n = chunk.size();
    if (!firstFinite_) {
        for (std::size_t i = 0; i < n; ++i) {
            const double p[3] = {wide.empty() ? chunk.positions[3 * i] : wide[3 * i],
                                 wide.empty() ? chunk.positions[3 * i + 1] : wide[3 * i + 1],
                                 wide.empty() ? chunk.positions[3 * i + 2] : wide[3 * i + 2]};
            if (std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])) {
                firstFinite_ =
                    Eigen::Vector3d(std::floor(p[0]), std::floor(p[1]), std::floor(p[2]));
                break;
            }
        }
    }
    // An origin only where float would lose precision (kLargeCoordinate), at the first
    // finite point (a large value may come with an infinite one beside it).
    for (double v : wide) large_ = large_ || (std::isfinite(v) && std::abs(v) >= kLargeCoordinate);
    if (!origin_ && large_ && firstFinite_) {
        origin_ = *firstFinite_;
        if (handedOut_ > 0 && !origin_->isZero(0)) return false;
    }
    if (!origin_) handedOut_ += n;
    const Eigen::Vector3d origin = this->origin();
    chunk.origin = origin;
    if (wide.empty()) return true;
    for (std::size_t k = 0; k < wide.size(); ++k) {
        const double relative = wide[k] - origin[k % 3];
        chunk.positions[k] = static_cast<float>(relative);
        rounded_ += double(chunk.positions[k]) != relative && !std::isnan(relative);
        if (std::isfinite(relative) && !std::isfinite(chunk.positions[k])) {
            char text[200];
            std::snprintf(text, sizeof text,
                          "point %zu: %.17g is %.3g from the origin (%.17g), beyond float range "
                          "(magnitude up to 3.4e38)",
                          first + k / 3 + 1, wide[k], relative, origin[k % 3]);
            // Refused in finish(), after the rows: a whole read parses every row first, so
            // a bad row later in the file is the error it reports. Before a finite point
            // the origin is provisional: the error stands if it stays zero (else a restart).
            const ErrorLocation at{file, -1, -1, "xyz"[k % 3] + std::string()};
            if (!deferred_) deferred_.emplace(at, text);
        }
    }
    std::vector<double>().swap(wide);
    return true;
}

void WidePositions::finish(std::vector<std::string>& notes) const {
    if (deferred_) throw InputError(deferred_->first, deferred_->second);
    const Eigen::Vector3d o = origin();
    if (!o.isZero(0)) {
        char text[160];
        std::snprintf(text, sizeof text,
                      "double coordinates kept relative to the origin (%.17g %.17g %.17g)", o.x(),
                      o.y(), o.z());
        notes.push_back(text);
    }
    if (rounded_)
        notes.push_back(
            "coordinates: " + std::to_string(rounded_) +
            " values rounded to float relative to the origin (BDE stores positions as float)");
}

void throwEndsEarly(const ErrorLocation& declaredAt, std::size_t declared, const std::string& rows,
                    std::size_t read) {
    throw InputError(declaredAt, "declares " + std::to_string(declared) + " " + rows +
                                     ", the file ends after " + std::to_string(read));
}

ColumnRows::ColumnRows(std::vector<Column> columns, AsciiRows rows, const TextScanner& text)
    : columns_(std::move(columns)),
      count_(rows.count),
      ascii_(true),
      rows_(std::move(rows)),
      text_(text),
      textStart_(text.offset()),
      file_(text.file()),
      rounded_(columns_.size(), 0),
      overflowed_(columns_.size(), 0) {}

ColumnRows::ColumnRows(std::vector<Column> columns, std::size_t count, const ErrorLocation& where,
                       const unsigned char* data, std::size_t recordSize, bool bigEndian)
    : columns_(std::move(columns)),
      count_(count),
      where_(where),
      data_(data),
      recordSize_(recordSize),
      bigEndian_(bigEndian),
      file_(where.file),
      rounded_(columns_.size(), 0),
      overflowed_(columns_.size(), 0) {}

std::size_t ColumnRows::consumed() const {
    return ascii_ ? text_.offset() - textStart_ : done_ * recordSize_;
}

void ColumnRows::reportTo(ProgressMeter* meter) {
    meter_ = meter;
    if (ascii_) text_.reportTo(meter);
}

std::size_t ColumnRows::next(PointCloud& chunk, std::size_t most, std::vector<double>& wide,
                             std::vector<std::uint32_t>& colourValues) {
    chunk = PointCloud{};
    const std::size_t wanted = std::min(most, count_ - done_);
    // ASCII: allocate no more rows than the text left can hold (asciiRowCapacity), so that a
    // count that lies costs nothing.
    const std::size_t capacity =
        ascii_ ? asciiRowCapacity(wanted, text_.remaining().size(), columns_.size()) : wanted;
    const std::vector<Binding> bindings = bindColumns(
        columns_, capacity, chunk, ascii_ ? rows_.fieldsAt : where_, &wide, &colourValues);
    for (std::size_t i = 0; i < wanted; ++i) {
        if (ascii_) {
            if (rows_.skipComments) text_.skipEmptyAndCommentLines();
            if (text_.atEnd() || i == capacity)
                throwEndsEarly(rows_.declaredAt, count_, rows_.rows, done_ + i);
            parseAsciiRow(text_, bindings, i, done_);
            text_.expectLineEnd(rows_.row + " " + std::to_string(done_ + i + 1));
        } else {
            decodeBinaryRow(data_ + (done_ + i) * recordSize_, bindings, i, bigEndian_, file_,
                            done_);
            if (meter_) meter_->reached(done_ + i);
        }
    }
    done_ += wanted;
    for (std::size_t c = 0; c < bindings.size(); ++c) {
        overflowed_[c] += bindings[c].overflowed;
        rounded_[c] += bindings[c].rounded;
    }
    return wanted;
}

void ColumnRows::finish(std::vector<std::string>& notes) const {
    // After every row, as a whole read refuses them: a bad row anywhere comes first.
    for (std::size_t c = 0; c < columns_.size(); ++c)
        if (overflowed_[c])
            throw InputError(ErrorLocation{file_, -1, -1, columns_[c].name},
                             std::to_string(overflowed_[c]) + " values " + kBeyondFloat);
    for (std::size_t c = 0; c < columns_.size(); ++c)
        if (rounded_[c])
            notes.push_back("field '" + columns_[c].name + "': " + std::to_string(rounded_[c]) +
                            " values rounded to float (BDE stores attributes as float)");
}

bool nextColumnChunk(ColumnRows& rows, WidePositions& positions, ColourDepth& colours,
                     const StreamDecisions& decisions, const std::string& file, PointCloud& chunk,
                     std::size_t most) {
    std::vector<double> wide;
    std::vector<std::uint32_t> colourValues;
    const std::size_t first = rows.done();
    const std::size_t got = rows.next(chunk, most, wide, colourValues);
    const bool coloured = colours.take(colourValues, rows.channelBits(), chunk.colors.data());
    if (!positions.apply(chunk, wide, first, file) || !coloured) {
        StreamDecisions again = decisions;
        again.origin = positions.decided();
        again.wideColour = colours.wide();
        throw StreamRestart{again};
    }
    chunk.width = static_cast<std::uint32_t>(chunk.size());
    return got > 0;
}

}  // namespace bde::io::detail
