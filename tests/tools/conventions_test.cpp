// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// What the README promises of every tool: -q, one-line errors with exit 1 for bad options
// (PCL-style single-dash options answered with the right spelling), and - for output.
#include "test_support.h"

namespace bde {
namespace {

using test::dataPath;
using test::run;
using test::TempDir;
using test::toolPath;

const char* const kTools[] = {"bde-convert", "bde-info", "bde-normals", "bde-kdbuild",
                              "bde-render",  "bde-view", "bde-bench"};

TEST(ToolConventions, EveryToolTakesQuiet) {
    for (const char* tool : kTools) {
        if (std::string(tool) == "bde-bench") continue;  // its report is its product
        auto r = run(toolPath(tool) + " --help");
        EXPECT_EQ(r.exitCode, 0) << tool;
        EXPECT_NE(r.stdoutText.find("-q,--quiet"), std::string::npos) << tool << " has no -q";
    }
    auto r = run(toolPath("bde-info") + " -q " + dataPath("bunny.pcd"));
    EXPECT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_NE(r.stdoutText.find("points:    397"), std::string::npos);
}

TEST(ToolConventions, AnUnknownOptionIsOneLineAndExitOne) {
    for (const char* tool : kTools) {
        auto r = run(toolPath(tool) + " --no-such-option");
        EXPECT_EQ(r.exitCode, 1) << tool;
        EXPECT_EQ(std::count(r.stderrText.begin(), r.stderrText.end(), '\n'), 1)
            << tool << ": " << r.stderrText;
        EXPECT_EQ(r.stderrText.rfind(std::string(tool) + ": error: ", 0), 0u) << r.stderrText;
        EXPECT_NE(r.stderrText.find("(see " + std::string(tool) + " --help)"), std::string::npos)
            << r.stderrText;
    }
}

TEST(ToolConventions, PclStyleSingleDashOptionsAreAnsweredWithTwoDashes) {
    TempDir tmp;
    auto r = run(toolPath("bde-normals") + " " + dataPath("bunny.pcd") + " " + tmp.file("n.ply") +
                 " -radius 0.01");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.stderrText, "bde-normals: error: -radius: BDE options take two dashes: --radius\n");
    EXPECT_EQ(tmp.entries(), std::vector<std::string>{});
    // Short options stay as they are.
    r = run(toolPath("bde-normals") + " " + dataPath("bunny.pcd") + " " + tmp.file("n.ply") +
            " -k 16 -q");
    EXPECT_EQ(r.exitCode, 0) << r.stderrText;
}

TEST(ToolConventions, BdeRenderWritesItsImageToStandardOutput) {
    TempDir tmp;
    test::writeText(
        tmp.file("s.xml"),
        R"(<scene><camera p_x="-0.02" p_y="0.11" p_z="0.45" d_x="-0.02" d_y="0.11" d_z="0" up_x="0" up_y="1" up_z="0" angle_y="30"/>
                    <render width="16" height="12" illumination="unlit"/>
                    <data d_path=")" +
            dataPath("bun_zipper_res3.ply") + R"("/></scene>)");
    auto r =
        run(toolPath("bde-render") + " " + tmp.file("s.xml") + " -o - -q | head -c 8 | od -An -c");
    EXPECT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_NE(r.stdoutText.find("P   N   G"), std::string::npos) << r.stdoutText;
    r = run(toolPath("bde-render") + " " + tmp.file("s.xml") + " -o - --format pfm -q > " +
            tmp.file("o.pfm"));
    EXPECT_EQ(r.exitCode, 0) << r.stderrText;
    EXPECT_EQ(test::readText(tmp.file("o.pfm")).substr(0, 3), "PF\n");
    r = run(toolPath("bde-render") + " " + tmp.file("s.xml") + " -o out.tif");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.stderrText,
              "bde-render: error: out.tif: expected an image path ending in .png or "
              ".pfm, or --format png|pfm\n");
}

}  // namespace
}  // namespace bde
