// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Streamed reads and conversions (cloud_stream.h) over the formats' chunk readers and row
// writers (formats.h), and the whole-cloud loops that share them.
#include "bde/io/cloud_stream.h"

#include <limits>
#include <memory>
#include <optional>

#include "bde/core/error.h"
#include "bde/io/atomic_output.h"
#include "bde/io/file_util.h"

#include "formats.h"

namespace bde::io {

namespace detail {

CloudSummary CloudSummary::of(const PointCloud& cloud) {
    return {cloud.size(), cloud.width, cloud.height, countInvalid(cloud) == 0};
}

void writeAllRows(RowWriter& writer, const PointCloud& cloud, ByteSink& sink,
                  std::vector<std::string>& notes) {
    if (writer.needsStatistics()) writer.observe(cloud);
    sink.buffer += writer.header(cloud, CloudSummary::of(cloud), notes);
    writer.rows(cloud, sink);
    writer.finish(notes);
}

std::unique_ptr<RowWriter> rowWriter(Format format, Encoding encoding) {
    switch (format) {
        case Format::Bde:
            return bdeRowWriter();
        case Format::Xyz:
            return xyzRowWriter();
        case Format::Ply:
            return plyRowWriter(encoding == Encoding::Binary);
        case Format::Pcd:
            if (encoding == Encoding::BinaryCompressed) return nullptr;
            return pcdRowWriter(encoding == Encoding::Binary);
        case Format::Las:
            return lasRowWriter();
    }
    return nullptr;
}

PointCloud readAllChunks(PointChunks& chunks, ReadReport& report) {
    PointCloud cloud;
    chunks.next(cloud, std::numeric_limits<std::size_t>::max());
    chunks.finish(report);
    if (chunks.height > 1) {
        cloud.width = chunks.width;
        cloud.height = chunks.height;
    }
    return cloud;
}

}  // namespace detail

namespace {

using detail::CloudSummary;
using detail::StreamDecisions;
using detail::StreamRestart;

// The chunk reader of `format`; null where the file is read whole (BDE version 1).
std::unique_ptr<detail::PointChunks> chunksOf(Format format, std::string_view bytes,
                                              const std::string& name, ReadReport& report,
                                              const StreamDecisions& decisions,
                                              const Progress& progress) {
    switch (format) {
        case Format::Pcd:
            return detail::pcdChunks(bytes, name, report, decisions, progress);
        case Format::Ply:
            return detail::plyChunks(bytes, name, report, decisions, progress);
        case Format::Xyz:
            return detail::xyzChunks(bytes, name, report, decisions, progress);
        case Format::Las:
            return detail::lasChunks(bytes, name, report, decisions, progress);
        case Format::Bde:
            return detail::bdeChunks(bytes, name, report, progress);
    }
    return nullptr;
}

// One pass over a file's chunks as readCloudFromMemory reads the file: invalid points
// dropped (or counted), the mapped pages behind the reader released, the layout the whole
// cloud would end with.
class ChunkPass {
  public:
    ChunkPass(const FileBytes& file, const std::string& name, Format format,
              const ReadOptions& options, const StreamDecisions& decisions,
              const Progress& progress)
        : file_(file), keepInvalid_(options.keepInvalid) {
        report_.format = format;
        if (!decisions.readWhole)
            chunks_ = chunksOf(format, file.view(), name, report_, decisions, progress);
        if (chunks_) chunks_->release = [&file](std::size_t offset) { file.release(offset); };
    }

    // False: the format is read whole.
    bool streams() const { return chunks_ != nullptr; }

    // The next chunk as a consumer gets it; false, with an empty chunk, at the end.
    bool next(PointCloud& chunk, std::size_t most) {
        const bool more = chunks_->next(chunk, most);
        file_.release(chunks_->consumed());
        if (!prototype_) {  // before invalid points drop: their fields are the file's
            prototype_ = chunk.size() > 1 ? selectPoints(chunk, {0}) : chunk;
            if (chunks_->height > 1)
                pinhole_.emplace(chunks_->width, chunks_->height, chunk.viewpoint);
        }
        if (pinhole_) addToPinholeFit(chunk, report_.pointsRead, *pinhole_);
        report_.pointsRead += chunk.size();
        detail::keepOrDropInvalid(chunk, keepInvalid_, report_);
        // An object index is named over the whole file only, which is then read whole.
        if (!chunk.hasObjectIndex()) chunk.validate();
        kept_ += chunk.size();
        return more;
    }

    // One point (or none) with the fields, origin, grid and viewpoint of the file; after
    // the first next(). `all`: the cloud's (no fields if no point is kept).
    PointCloud prototype(bool all = false) const {
        return all && kept_ == 0 ? selectPoints(*prototype_, {}) : *prototype_;
    }
    bool hasObjectIndex() const { return prototype_ && prototype_->hasObjectIndex(); }

    // What the header promises before the first chunk.
    CloudSummary predicted() {
        const std::size_t n = chunks_->declaredPoints();
        if (chunks_->height > 1) return {n, chunks_->width, chunks_->height, true};
        return {n, static_cast<std::uint32_t>(n), 1, true};
    }
    // What the whole cloud turned out to be: organized if the file is and no point dropped.
    CloudSummary summary() const {
        const bool dense = keepInvalid_ ? report_.invalidKept == 0 : true;
        if (chunks_->height > 1 && report_.invalidDropped == 0)
            return {kept_, chunks_->width, chunks_->height, dense};
        return {kept_, static_cast<std::uint32_t>(kept_), 1, dense};
    }
    StreamInfo info() {
        return {report_.format, chunks_->declaredPoints(), chunks_->width, chunks_->height, true};
    }
    ReadReport finish() {
        chunks_->finish(report_);
        if (pinhole_) report_.pinhole = pinhole_->result();
        return report_;
    }

  private:
    const FileBytes& file_;
    bool keepInvalid_;
    ReadReport report_;
    std::unique_ptr<detail::PointChunks> chunks_;
    std::optional<PointCloud> prototype_;
    std::optional<PinholeFit> pinhole_;  // an organized file's grid
    std::size_t kept_ = 0;
};

struct InputFile {
    FileBytes file;
    std::string name;  // for messages
    Format format;
    ReadOptions options;  // with the format resolved

    InputFile(const std::string& path, const ReadOptions& read)
        : file(readFileOrStdin(path, FileAccess::Sequential)),
          name(path == "-" ? "<stdin>" : path),
          options(read) {
        format = detail::inputFormat(path, file.view(), read);
        options.format = format;
        detail::checkReadable(file.view(), name, format);
    }
    PointCloud readWhole(ReadReport& report) const {
        return readCloudFromMemory(file.view(), name, options, &report);
    }
};

// Hands a whole cloud on as chunks.
ReadReport wholeAsChunks(const InputFile& in, ChunkConsumer& consumer, std::size_t most) {
    ReadReport report;
    const PointCloud cloud = in.readWhole(report);
    consumer.begin({in.format, report.pointsRead, cloud.width, cloud.height, false});
    std::vector<std::size_t> which;
    for (std::size_t first = 0; first == 0 || first < cloud.size(); first += most) {
        which.clear();
        for (std::size_t i = first; i < std::min(cloud.size(), first + most); ++i)
            which.push_back(i);
        consumer.chunk(selectPoints(cloud, which));
        if (cloud.size() - first <= most) break;
    }
    return report;
}

}  // namespace

ReadReport streamCloud(const std::string& path, const ReadOptions& options, ChunkConsumer& consumer,
                       std::size_t chunkPoints) {
    const InputFile in(path, options);
    StreamDecisions decisions;
    for (;;) {
        try {
            ChunkPass pass(in.file, in.name, in.format, in.options, decisions, options.progress);
            if (!pass.streams()) return wholeAsChunks(in, consumer, chunkPoints);
            PointCloud chunk;
            bool more = pass.next(chunk, chunkPoints);
            // Objects named after the largest index need the whole file first.
            if (pass.hasObjectIndex()) return wholeAsChunks(in, consumer, chunkPoints);
            consumer.begin(pass.info());
            consumer.chunk(chunk);  // at least one, empty when the file has no point
            while (more) {
                more = pass.next(chunk, chunkPoints);
                if (more) consumer.chunk(chunk);
            }
            return pass.finish();
        } catch (const StreamRestart& restart) {
            decisions = restart.decisions;
        }
    }
}

namespace {

// `p` with the reports below an earlier one left out: a read that starts over (a
// StreamRestart) begins its passes again, and the bar must not run backwards.
Progress neverFalling(const Progress& p) {
    if (!p) return {};
    // Shared: every copy of the Progress (each pass has its own) keeps one highest report.
    return [p, highest = std::make_shared<double>(-1.0)](double f) {
        if (f < *highest) return;
        *highest = f;
        p(f);
    };
}

// A conversion: streamed when the formats and the input allow, else through a whole cloud.
class Conversion {
  public:
    Conversion(const InputFile& in, std::string out, const WriteOptions& write,
               const Progress& converting, std::size_t chunkPoints)
        : in_(in),
          outPath_(std::move(out)),
          write_(write),
          converting_(neverFalling(converting)),
          chunkPoints_(chunkPoints) {
        std::tie(format_, encoding_) = detail::outputFormat(outPath_, write);
        detail::checkEncoding(format_, encoding_);
        writer_ = detail::rowWriter(format_, encoding_);
    }

    ConvertReport run(std::vector<std::string>& notes) {
        std::optional<ConvertReport> report;
        StreamDecisions decisions;
        std::optional<CloudSummary> exact;
        while (writer_ && in_.file.mapped() && !report) {
            try {
                report = streamed(decisions, exact, notes);
                if (!report) break;
            } catch (const StreamRestart& restart) {
                decisions = restart.decisions;
                output().rewind();
            }
        }
        if (!report) report = whole(notes);
        output().commit();
        return *report;
    }

  private:
    AtomicOutput& output() {
        if (!output_) output_ = std::make_unique<AtomicOutput>(outPath_);
        return *output_;
    }

    // The first chunks read and the output opened, the rows as they come; null when the
    // input is read whole (BDE, or a cloud with an object index). A pipe or device, which cannot be
    // patched or rewound, gets a counting pass first: then `exact` is what the header says.
    std::optional<ConvertReport> streamed(StreamDecisions& decisions,
                                          std::optional<CloudSummary>& exact,
                                          std::vector<std::string>& notes) {
        // A pipe cannot be patched, and LAS's header needs every point: count first. The
        // counting pass is then the first half of the progress, the writing the second;
        // the pass that only looks at the first chunk reports nothing.
        const bool counts = (output().writesThrough() || writer_->needsStatistics()) && !exact;
        const Progress progress = counts  ? Progress{}
                                  : exact ? progressPart(converting_, 0.5, 1.0)
                                          : converting_;
        ChunkPass pass(in_.file, in_.name, in_.format, in_.options, decisions, progress);
        if (!pass.streams()) return std::nullopt;
        PointCloud chunk;
        bool more = pass.next(chunk, chunkPoints_);
        if (pass.hasObjectIndex()) return std::nullopt;
        if (counts) {
            exact = countingPass(decisions);
            if (!exact) return std::nullopt;
            return streamed(decisions, exact, notes);  // nothing was written yet
        }
        PointCloud prototype = pass.prototype();
        if (exact && exact->points == 0) prototype = selectPoints(prototype, {});
        std::vector<std::string> headerNotes;
        const std::string header =
            writer_->header(prototype, exact ? *exact : pass.predicted(), headerNotes);
        detail::ByteSink sink;
        sink.flush = [this](std::string_view bytes) { output().write(bytes); };
        sink.buffer.reserve(detail::ByteSink::kChunk + 4096);
        sink.buffer = header;
        writer_->rows(chunk, sink);
        while (more) {
            more = pass.next(chunk, chunkPoints_);
            writer_->rows(chunk, sink);
        }
        sink.finish();
        ConvertReport report;
        report.read = pass.finish();
        notes.insert(notes.end(), report.read.notes.begin(), report.read.notes.end());
        const CloudSummary s = pass.summary();
        const PointCloud written = pass.prototype(true);
        if (exact) {  // the header was the final one
            notes.insert(notes.end(), headerNotes.begin(), headerNotes.end());
        } else {
            const std::string final = writer_->header(written, s, notes);
            if (final != header) output().replaceStart(header.size(), final);
        }
        writer_->finish(notes);
        report.written = s.points;
        report.width = s.width;
        report.height = s.height;
        report.fields = written.fieldNames();
        report.streamed = true;
        return report;
    }

    // Reads every chunk, writing nothing: the decisions and the summary of the whole file,
    // and the writer's statistics; none if the file must be read whole.
    std::optional<CloudSummary> countingPass(StreamDecisions& decisions) {
        for (;;) {
            try {
                writer_ = detail::rowWriter(format_, encoding_);  // no statistics yet
                ChunkPass pass(in_.file, in_.name, in_.format, in_.options, decisions,
                               progressPart(converting_, 0.0, 0.5));
                if (!pass.streams()) return std::nullopt;
                PointCloud chunk;
                bool more = true;
                while (more) {
                    more = pass.next(chunk, chunkPoints_);
                    if (writer_->needsStatistics()) writer_->observe(chunk);
                }
                return pass.summary();
            } catch (const StreamRestart& restart) {
                decisions = restart.decisions;
            }
        }
    }

    ConvertReport whole(std::vector<std::string>& notes) {
        ConvertReport report;
        const PointCloud cloud = in_.readWhole(report.read);
        notes.insert(notes.end(), report.read.notes.begin(), report.read.notes.end());
        detail::writeToOutput(cloud, format_, encoding_, output(), &notes, write_.progress);
        report.written = cloud.size();
        report.width = cloud.width;
        report.height = cloud.height;
        report.fields = cloud.fieldNames();
        return report;
    }

    const InputFile& in_;
    std::string outPath_;
    WriteOptions write_;
    Progress converting_;
    std::size_t chunkPoints_;
    Format format_ = Format::Bde;
    Encoding encoding_ = Encoding::Binary;
    std::unique_ptr<detail::RowWriter> writer_;
    std::unique_ptr<AtomicOutput> output_;
};

}  // namespace

ConvertReport convertCloud(const std::string& in, const std::string& out, const ReadOptions& read,
                           const WriteOptions& write, std::vector<std::string>* notes,
                           const Progress& converting, std::size_t chunkPoints) {
    std::vector<std::string> local;
    const InputFile input(in, read);
    return Conversion(input, out, write, converting, chunkPoints).run(notes ? *notes : local);
}

}  // namespace bde::io
