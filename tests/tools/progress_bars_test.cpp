// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The tools' progress bars (tools/common/progress_bar.h) as a user sees them: with
// --progress one bar per long phase, each ending at 100% on a line of its own; none with
// -q or when stderr is not a terminal; an error after a bar on a line of its own.
#include <algorithm>
#include <cctype>
#include <sstream>

#include "bde/io/cloud_io.h"

#include "test_support.h"

namespace bde {
namespace {

using test::run;
using test::TempDir;
using test::toolPath;

// The phases whose bar reached 100% ("<tool>: <phase> [###...] 100%"), in order.
std::vector<std::string> finishedPhases(const std::string& tool, const std::string& stderrText) {
    std::vector<std::string> phases;
    std::string text = stderrText;
    std::replace(text.begin(), text.end(), '\r', '\n');
    std::istringstream lines(text);
    const std::string prefix = tool + ": ";
    for (std::string line; std::getline(lines, line);) {
        const std::size_t bar = line.find(" [");
        if (line.rfind(prefix, 0) != 0 || bar == std::string::npos ||
            line.find("] 100%") == std::string::npos)
            continue;
        phases.push_back(line.substr(prefix.size(), bar - prefix.size()));
    }
    return phases;
}

// A cloud of 3000 points without normals and one with them (and radii).
struct Clouds {
    TempDir tmp;
    std::string bare = tmp.file("bare.pcd"), full = tmp.file("full.ply");
    Clouds() {
        PointCloud c = test::randomCloud(3000, 4);
        io::writeCloud(c, full);
        c.normals.clear();
        c.radii.clear();
        io::writeCloud(c, bare);
    }
};

using Phases = std::vector<std::string>;

struct Case {
    std::string tool, arguments;
    Phases phases;
};

// Runs a case's tool with its arguments and `flags`.
test::CommandResult runCase(const Case& c, const std::string& flags = "") {
    return run(toolPath(c.tool) + " " + c.arguments + " " + flags);
}

// Every tool with long phases, on `clouds`, with the phases it reports.
std::vector<Case> everyToolsPhases(const Clouds& clouds) {
    const std::string out = clouds.tmp.file("out.pcd");
    const std::string scene = clouds.tmp.file("scene.xml");
    test::writeText(scene, "<scene><object path=\"" + clouds.bare +
                               "\"/><render width=\"32\" height=\"24\"/></scene>");
    return {
        {"bde-convert", clouds.bare + " " + out, {"converting"}},  // streamed
        {"bde-convert",                                            // through a whole cloud
         clouds.bare + " " + out + " --encoding binary_compressed",
         {"reading", "writing"}},
        {"bde-info", clouds.bare, {"reading", "spacing"}},
        {"bde-normals",
         clouds.bare + " " + out + " --orient mst",
         {"reading", "estimating normals", "orienting", "writing"}},
        {"bde-kdbuild",
         clouds.bare + " -o " + clouds.tmp.file("t.kdt"),
         {"reading", "estimating normals", "surfel radii", "building the tree"}},
        {"bde-kdbuild",
         clouds.full + " -o " + clouds.tmp.file("t.kdt"),
         {"reading", "building the tree"}},
        {"bde-render",
         scene + " -o " + clouds.tmp.file("i.png"),
         {"reading", "estimating normals", "surfel radii", "building the tree", "rendering"}},
    };
}

TEST(ProgressBars, EveryToolShowsEachLongPhaseWithProgress) {
    Clouds clouds;
    for (const Case& c : everyToolsPhases(clouds)) {
        SCOPED_TRACE(c.tool + " " + c.arguments);
        const auto r = runCase(c, "--progress");
        ASSERT_EQ(r.exitCode, 0) << r.stderrText;
        EXPECT_EQ(finishedPhases(c.tool, r.stderrText), c.phases) << r.stderrText;
        // Each bar ends its line: the summary lines start with the tool's name.
        EXPECT_EQ(r.stderrText.find("% " + c.tool), std::string::npos) << r.stderrText;

        const auto quiet = runCase(c, "--progress -q");
        ASSERT_EQ(quiet.exitCode, 0) << quiet.stderrText;
        EXPECT_EQ(quiet.stderrText.find('%'), std::string::npos) << "-q: " << quiet.stderrText;
        // stderr is a file here, not a terminal: no bars unless asked for.
        const auto file = runCase(c);
        EXPECT_EQ(file.stderrText.find(" ["), std::string::npos) << file.stderrText;
    }
}

// A line of --progress=lines, "progress F PHASE": F with two decimals in [0, 1], PHASE
// lower-case words. Returns false for anything else.
bool parseProgressLine(const std::string& line, double& fraction, std::string& phase) {
    const std::string prefix = "progress ";
    if (line.rfind(prefix, 0) != 0 || line.size() < prefix.size() + 6) return false;
    const std::string number = line.substr(prefix.size(), 4);
    const bool digits = std::isdigit((unsigned char)number[0]) && number[1] == '.' &&
                        std::isdigit((unsigned char)number[2]) &&
                        std::isdigit((unsigned char)number[3]);
    if (!digits || line[prefix.size() + 4] != ' ') return false;
    fraction = std::stod(number);
    phase = line.substr(prefix.size() + 5);
    const bool words = !phase.empty() && std::isalpha((unsigned char)phase.front()) &&
                       std::isalpha((unsigned char)phase.back()) &&
                       std::all_of(phase.begin(), phase.end(), [](char c) {
                           return c == ' ' || std::islower((unsigned char)c);
                       });
    return words && fraction <= 1.0;
}

// --progress=lines, the form for programs: every line of progress is exactly
// "progress F PHASE" (F with two decimals), each phase from 0.00 rising to 1.00, the phases
// in the order the bars show them; no bar, no carriage return.
TEST(ProgressBars, LinesForProgramsNameEachPhaseAndItsFraction) {
    Clouds clouds;
    for (const Case& c : everyToolsPhases(clouds)) {
        SCOPED_TRACE(c.tool + " " + c.arguments);
        const auto r = runCase(c, "--progress=lines");
        ASSERT_EQ(r.exitCode, 0) << r.stderrText;
        EXPECT_EQ(r.stderrText.find('\r'), std::string::npos);
        EXPECT_EQ(r.stderrText.find(" ["), std::string::npos);
        Phases phases;
        double last = 1;
        std::istringstream lines(r.stderrText);
        for (std::string text; std::getline(lines, text);) {
            if (text.rfind("progress ", 0) != 0) continue;  // the tool's summary lines
            double fraction = 0;
            std::string phase;
            ASSERT_TRUE(parseProgressLine(text, fraction, phase)) << text;
            if (last == 1) {  // a phase starts
                EXPECT_EQ(fraction, 0.0) << text;
                phases.push_back(phase);
            } else {
                EXPECT_EQ(phase, phases.back()) << text;
                EXPECT_GT(fraction, last) << text;
            }
            last = fraction;
        }
        EXPECT_EQ(last, 1.0);
        EXPECT_EQ(phases, c.phases) << r.stderrText;
        const auto quiet = runCase(c, "--progress=lines -q");
        EXPECT_EQ(quiet.stderrText.find("progress "), std::string::npos) << quiet.stderrText;
    }
    const auto bad = run(toolPath("bde-info") + " " + clouds.bare + " --progress=dots");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.stderrText.find(
                  "--progress: expected --progress alone or --progress=lines, not 'dots'"),
              std::string::npos)
        << bad.stderrText;
}

TEST(ProgressBars, AnErrorAfterABarStartsOnALineOfItsOwn) {
    TempDir tmp;
    std::string rows;
    for (int i = 0; i < 5000; ++i) rows += std::to_string(i) + " 0 0\n";
    test::writeText(tmp.file("bad.xyz"), rows + "1 2 x\n");
    const auto r = run(toolPath("bde-convert") + " " + tmp.file("bad.xyz") + " " +
                       tmp.file("o.pcd") + " --progress");
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.stderrText.find("bde-convert: converting ["), std::string::npos) << r.stderrText;
    EXPECT_NE(r.stderrText.find("\nbde-convert: error: "), std::string::npos) << r.stderrText;
    EXPECT_NE(r.stderrText.find("line 5001"), std::string::npos) << r.stderrText;
}

}  // namespace
}  // namespace bde
