// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The per-format readers and writers behind cloud_io.h. Private to modules/io. Readers
// take the whole file in memory, its display name and a Progress (over the bytes or rows
// parsed); writers put the file's bytes into a ByteSink.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "bde/core/point_cloud.h"
#include "bde/core/progress.h"
#include "bde/io/cloud_io.h"

namespace bde::io::detail {

/// Where writers put their bytes: a buffer that is handed on in chunks of about 1 MiB
/// (to a file, say) when `flush` is set, or keeps everything otherwise. The rows written
/// are reported to `meter` when set.
struct ByteSink {
    static constexpr std::size_t kChunk = 1 << 20;
    std::string buffer;
    std::function<void(std::string_view)> flush;
    ProgressMeter* meter = nullptr;
    std::size_t rows = 0;

    /// Called by writers after each row: passes a full chunk on.
    void rowDone() {
        if (meter) meter->reached(++rows);
        if (flush && buffer.size() >= kChunk) {
            flush(buffer);
            buffer.clear();
        }
    }
    /// Passes on whatever is left.
    void finish() {
        if (flush && !buffer.empty()) {
            flush(buffer);
            buffer.clear();
        }
    }
};

PointCloud readBde(std::string_view bytes, const std::string& name, ReadReport& report,
                   const Progress& progress);
void writeBde(const PointCloud& cloud, ByteSink& sink, std::vector<std::string>& notes);

PointCloud readXyz(std::string_view bytes, const std::string& name, ReadReport& report,
                   const Progress& progress);
void writeXyz(const PointCloud& cloud, ByteSink& sink, std::vector<std::string>& notes);

PointCloud readPly(std::string_view bytes, const std::string& name, ReadReport& report,
                   const Progress& progress);
void writePly(const PointCloud& cloud, bool binary, ByteSink& sink,
              std::vector<std::string>& notes);

PointCloud readPcd(std::string_view bytes, const std::string& name, ReadReport& report,
                   const Progress& progress);
void writePcd(const PointCloud& cloud, Encoding encoding, ByteSink& sink,
              std::vector<std::string>& notes);

/// ASPRS LAS (las_read.cpp, las_write.cpp; the layout in las_layout.h).
PointCloud readLas(std::string_view bytes, const std::string& name, ReadReport& report,
                   const Progress& progress);
void writeLas(const PointCloud& cloud, ByteSink& sink, std::vector<std::string>& notes);

/// The most complete rows `bytes` of text can hold when each of `columns` values needs at
/// least one character and one separator (the last row may lack its newline): the cap on
/// what a header's count may make a reader allocate. Readers allocate one row more, so
/// that a short last row fails with its own line number.
inline std::size_t maxAsciiRows(std::size_t bytes, std::size_t columns) {
    return (bytes + 1) / (2 * (columns == 0 ? 1 : columns));
}

}  // namespace bde::io::detail
