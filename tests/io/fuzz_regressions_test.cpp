// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Every input the fuzzers found (fuzz/regressions/TARGET/) and every seed (fuzz/seeds/),
// read on every test run by the parser its folder names, in the normal build: each is read
// or refused with a one-line InputError naming the input, never anything else.
#include <filesystem>
#include <functional>
#include <map>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"
#include "bde/io/cloud_stream.h"
#include "bde/io/image_io.h"
#include "bde/io/scene_xml.h"
#include "bde/kdtree/tree_file.h"

#include "surfel_bvh_check.h"
#include "test_support.h"

namespace bde::io {
namespace {

using Parser = std::function<void(std::string_view bytes, const std::string& name)>;

// fuzz/fuzz_stream.cpp's check: a streamed read in chunks of 3 is the whole read, or is
// refused with the same message.
struct Concatenate : ChunkConsumer {
    PointCloud cloud;
    bool any = false;
    void begin(const StreamInfo&) override { *this = Concatenate{}; }
    void chunk(const PointCloud& c) override {
        if (any) appendPoints(cloud, c);
        if (!any) cloud = c;
        any = true;
    }
};

void streamAsWhole(std::string_view bytes) {
    test::TempDir tmp;
    const std::string path = tmp.file("input");
    test::writeText(path, std::string(bytes));
    std::string wholeError, streamError;
    PointCloud whole;
    try {
        whole = readCloud(path);
    } catch (const InputError& e) {
        wholeError = e.what();
    }
    Concatenate streamed;
    try {
        streamCloud(path, {}, streamed, 3);
    } catch (const InputError& e) {
        streamError = e.what();
    }
    EXPECT_EQ(streamError, wholeError);
    if (wholeError.empty()) test::expectSamePoints(streamed.cloud, whole);
    if (!wholeError.empty()) throw InputError(inFile("input"), "refused by both");
}

const std::map<std::string, Parser>& parsers() {
    static const std::map<std::string, Parser> table = {
        {"bde",
         [](auto b, auto& n) {
             readCloudFromMemory(b, n, {Format::Bde, false});
         }},
        {"pcd",
         [](auto b, auto& n) {
             readCloudFromMemory(b, n, {Format::Pcd, false});
         }},
        {"ply",
         [](auto b, auto& n) {
             readCloudFromMemory(b, n, {Format::Ply, false});
         }},
        {"xyz",
         [](auto b, auto& n) {
             readCloudFromMemory(b, n, {Format::Xyz, false});
         }},
        {"las",
         [](auto b, auto& n) {
             readCloudFromMemory(b, n, {Format::Las, false});
         }},
        {"stream", [](auto b, auto&) { streamAsWhole(b); }},
        {"scene_xml", [](auto b, auto&) { readSceneFromMemory(b, "/nonexistent/scene.xml"); }},
        {"light_file", [](auto b, auto& n) { readLightsFromMemory(b, n); }},
        {"surfel_tree",
         [](auto b, auto& n) {
             kdtree::TreeFileInfo info;
             kdtree::decodeSurfelTree(b, n, info);
         }},
        {"point_tree",
         [](auto b, auto& n) {
             kdtree::PointTreeFileInfo info;
             kdtree::decodePointTree(b, n, info);
         }},
        {"pfm", [](auto b, auto& n) { readPfmFromMemory(b, n); }},
        // The tool's own checks of these are replayed through bde-render --merge by
        // Parts.EveryKeptPartIsMergedOrRefusedInOneLine; here, the reading beneath them.
        {"exr_part",
         [](auto b, auto& n) {
             readExrPlacementFromMemory(b, n);
             readExrFromMemory(b, n);
         }},
        {"surfel_bvh",
         [](auto b, auto& n) {
             if (!fuzz::bvhAgreesWithBruteForce(b))
                 throw InternalError(n + ": the BVH and brute force disagree");
         }},
    };
    return table;
}

TEST(FuzzRegressions, EveryKeptInputIsReadOrRefusedInOneLine) {
    std::size_t inputs = 0;
    for (const char* kind : {"regressions", "seeds"}) {
        const std::filesystem::path root = std::filesystem::path(BDE_TEST_FUZZ_DIR) / kind;
        if (!std::filesystem::exists(root)) continue;
        for (const auto& folder : std::filesystem::directory_iterator(root)) {
            const std::string target = folder.path().filename().string();
            ASSERT_TRUE(parsers().count(target)) << "no parser for fuzz folder " << target;
            for (const auto& file : std::filesystem::directory_iterator(folder.path())) {
                SCOPED_TRACE(file.path().string());
                const std::string bytes = test::readText(file.path().string());
                try {
                    parsers().at(target)(bytes, "input");
                } catch (const InputError& e) {
                    const std::string message = e.what();
                    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
                    EXPECT_LE(message.size(), 1003u);
                }
                ++inputs;
            }
        }
    }
    EXPECT_GE(inputs, 5u);
}

TEST(FuzzRegressions, MessagesAreOneLineWhateverTheFileHolds) {
    // A token with control bytes and a newline-laden XML error, as the fuzzers found them.
    try {
        readCloudFromMemory("1 2 \x1b[31m\n", "p.xyz", {Format::Xyz, false});
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "p.xyz: line 1: point 1: z: expected a number, found '?[31m'");
    }
    const std::string huge(200000, 'x');
    try {
        readSceneFromMemory("<scene>\n<" + huge + " a='\n\n'", "s.xml");
        FAIL() << "expected an error";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        EXPECT_EQ(message.rfind("s.xml: line ", 0), 0u) << message;
        EXPECT_LE(message.size(), 1003u);
    }
}

}  // namespace
}  // namespace bde::io
