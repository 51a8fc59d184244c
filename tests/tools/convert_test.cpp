// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde-convert and bde-info as a user runs them: exit codes, one-line messages, pipelines
// through stdin/stdout, and no output file left behind by a failed run.
#include <cstdlib>
#include <limits>

#include "bde/io/cloud_io.h"

#include "test_support.h"

namespace bde {
namespace {

using test::dataPath;
using test::run;
using test::TempDir;

const std::string kConvert = test::toolPath("bde-convert");
const std::string kInfo = test::toolPath("bde-info");

int lineCount(const std::string& s) {
    return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

TEST(BdeConvert, PipelineThroughStdinAndStdoutKeepsEveryPoint) {
    TempDir tmp;
    auto r = run(kConvert + " " + dataPath("bun0.pcd") + " - --to pcd | " + kConvert + " - " +
                 tmp.file("b.ply"));
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    PointCloud original = io::readCloud(dataPath("bun0.pcd"));
    PointCloud back = io::readCloud(tmp.file("b.ply"));
    test::expectSamePoints(original, back);
    // Two summaries, one per stage.
    EXPECT_EQ(lineCount(r.stderrText), 2) << r.stderrText;
    EXPECT_NE(r.stderrText.find(
                  "read 397 points (pcd ascii), kept 397; fields: x y z nx ny nz curvature"),
              std::string::npos)
        << r.stderrText;
}

// From a pipe to a pipe: standard input is copied to a temporary file and streamed, and
// standard output, which cannot be patched, gets a counting pass first (invalid points
// dropped change the header's count). The bytes are those a file gets.
TEST(BdeConvert, FromStdinToStdoutEveryFormatGetsTheBytesAFileGets) {
    TempDir tmp;
    PointCloud cloud = test::randomCloud(3000, 5);
    cloud.positions[3 * 10] = std::numeric_limits<float>::quiet_NaN();
    const std::string in = tmp.file("in.pcd");
    io::writeCloud(cloud, in);
    for (const char* to : {"pcd", "ply", "xyz", "bde", "las"}) {
        SCOPED_TRACE(to);
        const std::string file = tmp.file(std::string("file.") + to);
        ASSERT_EQ(run(kConvert + " -q " + in + " " + file).exitCode, 0);
        const std::string piped = tmp.file(std::string("piped.") + to);
        auto r = run("cat " + in + " | " + kConvert + " -q - - --to " + to + " > " + piped);
        ASSERT_EQ(r.exitCode, 0) << r.stderrText;
        EXPECT_EQ(test::readText(piped), test::readText(file));
    }
    // A process substitution (a pipe by name) streams the same way.
    auto named = run("bash -c '" + kConvert + " -q <(cat " + in + ") " + tmp.file("named.ply") +
                     " --from pcd'");
    ASSERT_EQ(named.exitCode, 0) << named.stderrText;
    EXPECT_EQ(test::readText(tmp.file("named.ply")), test::readText(tmp.file("file.ply")));
    // Without a temporary folder, standard input is read into memory: the same bytes.
    auto r = run("cat " + in + " | TMPDIR=" + tmp.file("missing") + " " + kConvert + " -q - " +
                 tmp.file("memory.ply"));
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_EQ(test::readText(tmp.file("memory.ply")), test::readText(tmp.file("file.ply")));
}

// A cloud with objects written as every format that keeps an object index reads back, by
// bde-info and bde-convert (streamed or whole), with the same index and as many objects
// (named by number); a negative index in a file is refused naming the point.
TEST(BdeConvert, ObjectsWrittenToEveryFormatReadBack) {
    TempDir tmp;
    const PointCloud original = io::readCloud(dataPath("example_v2.bde"));
    ASSERT_EQ(original.objects.size(), 2u);
    for (const std::string out : {"o.pcd", "o.ply", "ascii.pcd", "ascii.ply"}) {
        SCOPED_TRACE(out);
        const std::string encoding = out.rfind("ascii", 0) == 0 ? " --ascii" : "";
        ASSERT_EQ(run(kConvert + " " + dataPath("example_v2.bde") + " " + tmp.file(out) + encoding +
                      " -q")
                      .exitCode,
                  0);
        const auto info = run(kInfo + " " + tmp.file(out));
        ASSERT_EQ(info.exitCode, 0) << info.stderrText;
        EXPECT_NE(info.stdoutText.find("objects:   2"), std::string::npos) << info.stdoutText;
        ASSERT_EQ(run(kConvert + " " + tmp.file(out) + " " + tmp.file("back.bde") + " -q").exitCode,
                  0);
        const PointCloud back = io::readCloud(tmp.file("back.bde"));
        EXPECT_EQ(back.objectIndex, original.objectIndex);
        ASSERT_EQ(back.objects.size(), 2u);
        EXPECT_EQ(back.objects[1].name, "object 1");
    }
    test::writeText(tmp.file("negative.ply"),
                    "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float "
                    "y\nproperty float z\nproperty int object\nend_header\n0 0 0 0\n1 1 1 -1\n");
    const auto r = run(kInfo + " " + tmp.file("negative.ply"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.stderrText, "bde-info: error: " + tmp.file("negative.ply") +
                                ": line 10: point 2: object: expected a non-negative object "
                                "index, found -1\n");
}

// An input without a size (a device, a pipe) is copied up to a limit, then refused in one
// line, exit 2, nothing written: /dev/zero never ends. A file size limit (ulimit -f) is
// reported the same way, not by SIGXFSZ; a limit that is not a size is a usage error.
TEST(BdeConvert, AnInputWithoutASizeIsCopiedUpToALimit) {
    TempDir tmp;
    const std::string out = tmp.file("o.ply");
    auto r = run("BDE_MAX_INPUT=4M " + kConvert + " /dev/zero " + out);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.stderrText.rfind("bde-convert: error: /dev/zero: more than 4194304 bytes, the most "
                                 "BDE copies of an input without a size into a temporary file",
                                 0),
              0u)
        << r.stderrText;
    r = run("BDE_MAX_INPUT=4M " + kInfo + " - < /dev/zero");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.stderrText.find("<stdin>: more than 4194304 bytes"), std::string::npos)
        << r.stderrText;
    r = run("ulimit -f 2048; " + kInfo + " /dev/zero");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.stderrText, "bde-info: error: /dev/zero: cannot copy to a temporary file in " +
                                std::string(std::getenv("TMPDIR") && *std::getenv("TMPDIR")
                                                ? std::getenv("TMPDIR")
                                                : "/tmp") +
                                ": File too large\n");
    r = run("BDE_MAX_INPUT=lots " + kInfo + " /dev/zero");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.stderrText,
              "bde-info: error: BDE_MAX_INPUT=lots: expected a size in bytes, with K, M, G or T "
              "for 1024s\n");
    EXPECT_EQ(tmp.entries(), std::vector<std::string>{});
}

TEST(BdeConvert, StdoutDefaultsToBdeAscii) {
    auto r = run(kConvert + " " + dataPath("bunny.pcd") + " - -q");
    ASSERT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.stdoutText.substr(0, 2), "2\n");
    EXPECT_EQ(r.stderrText, "");
}

TEST(BdeConvert, ReportsDroppedInvalidPointsAndKeepsThemOnRequest) {
    TempDir tmp;
    auto r = run(kConvert + " " + dataPath("table_scene_mug_stereo_textured.pcd") + " " +
                 tmp.file("t.pcd"));
    ASSERT_EQ(r.exitCode, 0);
    EXPECT_NE(r.stderrText.find(
                  "read 307200 points (pcd binary_compressed), kept 209280, dropped 97920 invalid"),
              std::string::npos)
        << r.stderrText;
    r = run(kConvert + " " + dataPath("table_scene_mug_stereo_textured.pcd") + " " +
            tmp.file("k.pcd") + " --keep-invalid");
    ASSERT_EQ(r.exitCode, 0);
    EXPECT_NE(r.stderrText.find("(97920 invalid kept), organized 640x480"), std::string::npos)
        << r.stderrText;
}

// bde-convert IN OUT refused: exit 2 and the one line "bde-convert: error: IN: <why>".
void expectRefused(const std::string& in, const std::string& out, const std::string& why) {
    const auto r = run(kConvert + " " + in + " " + out);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.stderrText, "bde-convert: error: " + in + ": " + why + "\n");
}

TEST(BdeConvert, BadInputExitsTwoWithOneLineAndNoOutputFile) {
    TempDir tmp;
    const std::string bad = tmp.file("bad.pcd");
    test::writeText(bad,
                    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
                    "WIDTH 2\nPOINTS 2\nDATA ascii\n1 2 3\n4 five 6\n");
    expectRefused(bad, tmp.file("out.ply"), "line 10: point 2: y: expected a number, found 'five'");
    EXPECT_EQ(tmp.entries(), std::vector<std::string>{"bad.pcd"});
}

TEST(BdeConvert, FailedRunNeverTruncatesAnExistingOutput) {
    TempDir tmp;
    const std::string out = tmp.file("out.pcd");
    test::writeText(out, "keep me");
    test::writeText(tmp.file("empty.xyz"), "");
    expectRefused(tmp.file("empty.xyz"), out, "empty file, expected a point cloud");
    EXPECT_EQ(test::readText(out), "keep me");
    EXPECT_EQ(tmp.entries(), (std::vector<std::string>{"empty.xyz", "out.pcd"}));
}

// A streamed conversion refuses a coordinate beyond float range after its rows are
// written to the temporary file: still exit 2, one line, and the old output untouched.
TEST(BdeConvert, AnErrorFoundAfterTheRowsWereWrittenLeavesTheOutputAsItWas) {
    TempDir tmp;
    const std::string bad = tmp.file("far.pcd");
    test::writeText(bad,
                    "# .PCD v0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nWIDTH 3\nHEIGHT 1\n"
                    "POINTS 3\nDATA ascii\n1e200 0 0\n0.5 0 0\n1 1 1\n");
    const std::string out = tmp.file("out.ply");
    test::writeText(out, "keep me");
    expectRefused(bad, out,
                  "x: point 2: 0.5 is -1e+200 from the origin (9.9999999999999997e+199), beyond "
                  "float range (magnitude up to 3.4e38)");
    EXPECT_EQ(test::readText(out), "keep me");
    EXPECT_EQ(tmp.entries(), (std::vector<std::string>{"far.pcd", "out.ply"}));
}

// A negative colour in a binary PLY (char red -1), found after the first rows were read:
// exit 2, the line names the point and the field, the old output is untouched.
TEST(BdeConvert, ANegativeColourInABinaryPlyIsRefusedAndTheOutputKept) {
    TempDir tmp;
    const std::string bad = tmp.file("neg.ply");
    std::string ply =
        "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\n"
        "property float y\nproperty float z\nproperty char red\nproperty char green\n"
        "property char blue\nend_header\n";
    for (const signed char red : {5, -1}) {
        const float xyz[3] = {1, 2, 3};
        ply.append(reinterpret_cast<const char*>(xyz), 12);
        ply += static_cast<char>(red);
        ply.append(2, '\0');
    }
    test::writeText(bad, ply);
    const std::string out = tmp.file("out.pcd");
    test::writeText(out, "keep me");
    expectRefused(bad, out, "point 2: red: expected a colour value of 0 or more, found -1");
    EXPECT_EQ(test::readText(out), "keep me");
    EXPECT_EQ(tmp.entries(), (std::vector<std::string>{"neg.ply", "out.pcd"}));
}

TEST(BdeConvert, MissingInputAndRandomBytesExitTwo) {
    TempDir tmp;
    auto r = run(kConvert + " " + tmp.file("nope.ply") + " " + tmp.file("o.pcd"));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.stderrText, "bde-convert: error: " + tmp.file("nope.ply") +
                                ": cannot open: No such file or directory\n");
    r = run("head -c 4096 /dev/urandom > " + tmp.file("noise.ply") + "; " + kConvert + " " +
            tmp.file("noise.ply") + " " + tmp.file("o.pcd"));
    EXPECT_EQ(r.exitCode, 2) << r.stderrText;
    EXPECT_EQ(lineCount(r.stderrText), 1) << r.stderrText;
    EXPECT_FALSE(std::filesystem::exists(tmp.file("o.pcd")));
}

TEST(BdeConvert, UsageErrorsExitOne) {
    TempDir tmp;
    const std::string in = dataPath("bunny.pcd");
    for (const std::string& args :
         {std::string(""), in, in + " " + tmp.file("o.pcd") + " --bogus",
          in + " " + tmp.file("o.xyz") + " --binary",
          in + " " + tmp.file("o.ply") + " --encoding binary_compressed",
          in + " " + tmp.file("o.laz"), in + " " + tmp.file("o.pcd") + " --ascii --binary",
          in + " " + tmp.file("o.pcd") + " --to laz", in + " " + tmp.file("o.las") + " --ascii"}) {
        SCOPED_TRACE(args);
        auto r = run(kConvert + " " + args);
        EXPECT_EQ(r.exitCode, 1) << r.stderrText;
        EXPECT_NE(r.stderrText.find("bde-convert: error: "), std::string::npos) << r.stderrText;
    }
    EXPECT_EQ(tmp.entries(), std::vector<std::string>{});
}

TEST(BdeConvert, HelpAndVersionExitZero) {
    auto r = run(kConvert + " --help");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.stdoutText.find("--keep-invalid"), std::string::npos);
    r = run(kConvert + " --version");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.stdoutText.substr(0, 12), "bde-convert ");
}

TEST(BdeConvert, FromOverridesSniffing) {
    // "1 2 3" sniffs as XYZ; --from bde makes it a (bad) BDE file.
    auto r = run("printf '1 2 3\\n' | " + kConvert + " - - --from bde");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.stderrText,
              "bde-convert: error: <stdin>: line 1: version: expected end of line, "
              "found '2'\n");
}

TEST(BdeInfo, SpacingOfARegularGridIsItsStep) {
    TempDir tmp;
    std::string grid;
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j)
            grid += std::to_string(0.5 * i) + " " + std::to_string(0.5 * j) + " 0\n";
    test::writeText(tmp.file("grid.xyz"), grid);
    auto r = run(kInfo + " " + tmp.file("grid.xyz"));
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_NE(r.stdoutText.find(
                  "spacing:   mean 0.5, median 0.5 (nearest-neighbour distance of 100 points)"),
              std::string::npos)
        << r.stdoutText;
}

TEST(BdeInfo, DescribesACloud) {
    auto r = run(kInfo + " " + dataPath("table_scene_mug_stereo_textured.pcd"));
    ASSERT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_NE(r.stdoutText.find("points:    307200"), std::string::npos) << r.stdoutText;
    EXPECT_NE(r.stdoutText.find("organized: 640 x 480"), std::string::npos);
    EXPECT_NE(r.stdoutText.find("invalid:   97920"), std::string::npos);
    EXPECT_NE(r.stdoutText.find("fields:    x y z red green blue"), std::string::npos);
    EXPECT_NE(r.stdoutText.find("spacing:"), std::string::npos);
    r = run(kInfo + " /nonexistent.pcd");
    EXPECT_EQ(r.exitCode, 2);
}

}  // namespace
}  // namespace bde
