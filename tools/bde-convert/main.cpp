// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde-convert: any supported cloud format to any other (BDE, PCD, PLY, XYZ, LAS), "-" for
// stdin/stdout, with a one-line summary of what was read and written. Streams a chunk of
// points at a time where the formats allow (bde/io/cloud_stream.h).
#include <iostream>
#include <optional>
#include <string>

#include "bde/io/atomic_output.h"
#include "bde/io/cloud_io.h"
#include "bde/io/cloud_stream.h"

#include "tool_main.h"

namespace {

constexpr const char* kTool = "bde-convert";

struct Options {
    std::string input, output;
    std::string from, to;  // empty: sniffed / from the extension
    std::string encoding;  // ascii, binary, binary_compressed; empty: binary
    bool ascii = false, binary = false;
    bool keepInvalid = false;
    int threads = 0;  // --threads: the run's budget (set at parse)
    bool quiet = false;
    std::string progress;  // --progress: "" (not given), "true" (bars) or "lines"
};

void parseArgs(CLI::App& app, Options& o) {
    app.add_option("IN", o.input, "input cloud, or - for stdin")->required();
    app.add_option("OUT", o.output, "output cloud, or - for stdout")->required();
    app.add_option("--from", o.from, "input format (default: sniffed from the content)")
        ->check(CLI::IsMember(bde::io::formatNames()));
    app.add_option("--to", o.to, "output format (default: from OUT's extension; bde for -)")
        ->check(CLI::IsMember(bde::io::formatNames()));
    app.add_option("--encoding", o.encoding, "PCD/PLY payload encoding (default: binary)")
        ->check(CLI::IsMember({"ascii", "binary", "binary_compressed"}));
    app.add_flag("--ascii", o.ascii, "same as --encoding ascii");
    app.add_flag("--binary", o.binary, "same as --encoding binary");
    app.add_flag("--keep-invalid", o.keepInvalid,
                 "keep points with NaN/Inf coordinates (and an organized width x height)");
    bde::tool::addProgressFlag(app, o.progress);
    bde::tool::addThreadsOption(app, o.threads, "threads for every phase (0: all cores)");
    app.add_flag("-q,--quiet", o.quiet, "print nothing but errors");
}

bde::io::Encoding validate(const Options& o, bde::io::Format outFormat) {
    using bde::io::Encoding;
    int given = o.ascii + o.binary + !o.encoding.empty();
    if (given > 1) throw bde::UsageError("give at most one of --ascii, --binary and --encoding");
    Encoding e = Encoding::Binary;
    if (o.ascii || o.encoding == "ascii") e = Encoding::Ascii;
    if (o.encoding == "binary_compressed") e = Encoding::BinaryCompressed;
    const bool text = outFormat == bde::io::Format::Bde || outFormat == bde::io::Format::Xyz;
    if (text && given && e != Encoding::Ascii)
        throw bde::UsageError(bde::io::formatName(outFormat) +
                              " is a text format; binary encodings need --to pcd or ply");
    if (outFormat == bde::io::Format::Ply && e == Encoding::BinaryCompressed)
        throw bde::UsageError("binary_compressed exists only for pcd");
    if (outFormat == bde::io::Format::Las && given && e != Encoding::Binary)
        throw bde::UsageError(
            "las is a binary format; ascii and binary_compressed need pcd or ply");
    return text ? Encoding::Ascii : e;
}

void run(const Options& o) {
    using namespace bde::io;
    Format outFormat = Format::Bde;
    if (!o.to.empty()) {
        outFormat = parseFormat(o.to);
    } else if (o.output != "-") {
        auto ext = formatFromExtension(o.output);
        if (!ext)
            throw bde::UsageError(o.output +
                                  ": cannot tell the output format from the "
                                  "extension; expected .bde .pcd .ply .xyz .las, or --to");
        outFormat = *ext;
    }
    const bde::tool::ProgressBars bars = bde::tool::progressBars(kTool, o.progress, o.quiet);
    WriteOptions w;
    w.format = outFormat;
    w.encoding = validate(o, outFormat);
    w.progress = bars.phase("writing");
    checkOutputPath(o.output);  // before the work (a whole cloud's read), not after it

    ReadOptions r;
    if (!o.from.empty()) r.format = parseFormat(o.from);
    r.keepInvalid = o.keepInvalid;
    r.progress = bars.phase("reading");
    std::vector<std::string> notes;
    // Streamed, reading and writing are one phase; through a whole cloud, two.
    const ConvertReport report =
        convertCloud(o.input, o.output, r, w, &notes, bars.phase("converting"));
    if (o.quiet) return;
    for (const auto& n : notes) std::cerr << kTool << ": note: " << n << '\n';
    std::string fields;
    for (const auto& f : report.fields) fields += (fields.empty() ? "" : " ") + f;
    const ReadReport& read = report.read;
    std::cerr << kTool << ": read " << read.pointsRead << " points (" << formatName(read.format)
              << " " << read.encoding << "), kept " << report.written;
    if (read.invalidDropped) std::cerr << ", dropped " << read.invalidDropped << " invalid";
    if (read.invalidKept) std::cerr << " (" << read.invalidKept << " invalid kept)";
    if (report.height > 1) std::cerr << ", organized " << report.width << "x" << report.height;
    std::cerr << "; fields: " << fields << '\n';
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{
        "Convert a point cloud between BDE ASCII, PCD, PLY, XYZ and LAS, a million points at "
        "a time where the formats allow (binary_compressed and BDE files with objects go "
        "through a whole cloud).",
        kTool};
    bde::tool::addVersionFlag(app, kTool);
    Options options;
    parseArgs(app, options);
    return bde::tool::runTool(kTool, app, argc, argv, [&] { run(options); });
}
