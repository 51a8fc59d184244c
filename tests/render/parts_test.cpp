// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// A render split among processes, through the real bde-render: parts rendered with --tile
// or --crop into .exr files placed by their data windows, assembled by --merge into the
// image the whole render writes, byte for byte (PNG, PFM, and EXR with passes, denoised
// or not), and the refusals: parts missing, overlapping, of another render (another seed,
// or a changed cloud), not parts.
#include <cstring>
#include <filesystem>
#include <fstream>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfPreviewImageAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfStringVectorAttribute.h>

#include "bde/core/error.h"
#include "bde/io/image_io.h"

#include "render_support.h"

namespace bde::render {
namespace {

// An emissive half plane (x < 0) beside a lit diffuse one, seen obliquely so that the
// horizon shows, 40 x 30 pixels; `render` adds attributes to <render>.
std::string scene(const std::string& render) {
    return std::string("<scene>") +
           R"(<camera p_x="0.2" p_y="-1.5" p_z="0.8" d_x="0" d_y="0" d_z="0" up_x="0" up_y="0" up_z="1" angle_y="60"/>
           <render width="40" height="30" )" +
           render + R"(/>
           <object path="left.xyz"><material diffuse="0 0 0" emission="3 3 3"/></object>
           <object path="right.xyz"><material diffuse="0.6 0.5 0.4"/></object>
           <light position="0.5 0 1" intensity="1 1 1"/></scene>)";
}

const char* kMonteCarlo =
    R"(illumination="montecarlo" AA="true" samples="6" max_depth="2" sample_emitters="true" adaptive="true" min_samples="2" noise_threshold="0.2")";

std::string bytesOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// Writes `exr` back as float channels with its placement and attributes, as no renderer
// would after the test has forged some values: the merge must refuse them.
void writeForged(const io::ExrChannels& exr, const std::string& path) {
    const io::ExrPlacement& p = exr.placement;
    Imf::Header header(
        Imath::Box2i({0, 0}, {p.width - 1, p.height - 1}),
        Imath::Box2i({p.window.x0, p.window.y0}, {p.window.x1 - 1, p.window.y1 - 1}));
    for (const auto& [name, value] : p.attributes) header.insert(name, Imf::StringAttribute(value));
    Imf::FrameBuffer frame;
    for (const auto& [name, values] : exr.channels) {
        header.channels().insert(name, Imf::Channel(Imf::FLOAT));
        char* origin =
            reinterpret_cast<char*>(const_cast<float*>(values.data())) -
            (std::ptrdiff_t(p.window.y0) * exr.width + p.window.x0) * std::ptrdiff_t(sizeof(float));
        frame.insert(name, Imf::Slice(Imf::FLOAT, origin, sizeof(float),
                                      sizeof(float) * std::size_t(exr.width)));
    }
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(exr.height);
}

// A 2 x 1 image of one float channel R = (0.5, 0.25) written with `header` (2 x 1).
void writeTwoPixels(Imf::Header header, const std::string& path) {
    header.channels().insert("R", Imf::Channel(Imf::FLOAT));
    const float values[2] = {0.5f, 0.25f};
    Imf::FrameBuffer frame;
    frame.insert("R", Imf::Slice(Imf::FLOAT, (char*)values, sizeof(float), 2 * sizeof(float)));
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(frame);
    file.writePixels(1);
}

class Parts : public ::testing::Test {
  protected:
    void SetUp() override { writeHalfPlanes(tmp); }

    // bde-render on scene.xml with `args`; expects `exitCode`.
    test::CommandResult tool(const std::string& args, int exitCode = 0) {
        auto r = test::run(kRender + " " + args);
        EXPECT_EQ(r.exitCode, exitCode) << args << "\n" << r.stderrText;
        return r;
    }
    std::string sceneFile(const std::string& render) {
        test::writeText(tmp.file("scene.xml"), scene(render));
        return tmp.file("scene.xml");
    }
    // Renders `partArgs` (one --tile or --crop each) into parts and merges them into `out`.
    void renderInParts(const std::string& xml, const std::vector<std::string>& partArgs,
                       const std::string& out, const std::string& extra = "") {
        std::string parts;
        for (std::size_t i = 0; i < partArgs.size(); ++i) {
            const std::string part = tmp.file("part" + std::to_string(i) + ".exr");
            tool(xml + " -q " + extra + " " + partArgs[i] + " -o " + part);
            parts += " " + part;
        }
        tool("--merge -q" + parts + " -o " + out);
    }
    TempDir tmp;
};

TEST_F(Parts, MergedTilesAreTheWholeRenderByteForByte) {
    struct Case {
        const char* render;
        const char* output;
        const char* extra;
    };
    for (const Case& c : {Case{kMonteCarlo, "png", ""}, Case{kMonteCarlo, "pfm", "--seed 3"},
                          Case{kMonteCarlo, "exr", "--denoise --passes albedo,noisy,samples"},
                          Case{kMonteCarlo, "exr", "--passes depth,emission,variance --half"},
                          Case{R"(illumination="hard" AA="true")", "png", ""}}) {
        SCOPED_TRACE(std::string(c.render) + " " + c.output + " " + c.extra);
        const std::string xml = sceneFile(c.render), ext = std::string(".") + c.output;
        tool(xml + " -q " + c.extra + " -o " + tmp.file("whole" + ext));
        renderInParts(xml, {"--tile 0/3", "--tile 1/3", "--tile 2/3"}, tmp.file("tiles" + ext),
                      c.extra);
        EXPECT_EQ(bytesOf(tmp.file("tiles" + ext)), bytesOf(tmp.file("whole" + ext)));
        // Crops side by side, their edges inside the renderer's 16-pixel tiles.
        renderInParts(xml, {"--crop 0,0,13,30", "--crop 13,0,40,11", "--crop 13,11,40,30"},
                      tmp.file("crops" + ext), std::string(c.extra) + " --threads 1");
        EXPECT_EQ(bytesOf(tmp.file("crops" + ext)), bytesOf(tmp.file("whole" + ext)));
    }
    // The orthographic camera splats into its depth buffer what the crop shows.
    std::string xml = scene(R"(illumination="hard" AA="true")");
    xml.replace(xml.find("angle_y=\"60\""), 12, R"(model="orthographic" ortho_width="2.5")");
    test::writeText(tmp.file("ortho.xml"), xml);
    tool(tmp.file("ortho.xml") + " -q -o " + tmp.file("whole.pfm"));
    renderInParts(tmp.file("ortho.xml"), {"--crop 0,0,40,17", "--crop 0,17,40,30"},
                  tmp.file("crops.pfm"));
    EXPECT_EQ(bytesOf(tmp.file("crops.pfm")), bytesOf(tmp.file("whole.pfm")));
}

TEST_F(Parts, APartIsAnExrPlacedByItsDataWindowWithEveryPass) {
    tool(sceneFile(kMonteCarlo) + " -q --denoise --tile 1/3 -o " + tmp.file("part.exr"));
    const io::ExrChannels part = io::readExr(tmp.file("part.exr"));
    EXPECT_EQ(part.placement.width, 40);
    EXPECT_EQ(part.placement.height, 30);
    EXPECT_TRUE((part.placement.window == PixelRect{0, 10, 40, 20}));
    EXPECT_EQ(part.width, 40);
    EXPECT_EQ(part.height, 10);
    for (const char* channel :
         {"R", "G", "B", "albedo.R", "normal.Z", "emission.G", "Z", "samples.V", "variance.V"})
        EXPECT_EQ(part.channels.count(channel), 1u) << channel;
    EXPECT_EQ(part.channels.count("noisy.R"), 0u) << "not denoised yet: the merge does";
    EXPECT_EQ(part.placement.attributes.at("bde.denoise"), "true");
    EXPECT_EQ(part.isHalf.at("R"), false);
}

TEST_F(Parts, PartsMissingOverlappingOrOfAnotherRenderAreRefusedAndNothingIsWritten) {
    const std::string xml = sceneFile(kMonteCarlo);
    for (int i = 0; i < 3; ++i)
        tool(xml + " -q --tile " + std::to_string(i) + "/3 -o " +
             tmp.file("p" + std::to_string(i) + ".exr"));
    tool(xml + " -q --seed 7 --tile 2/3 -o " + tmp.file("seed7.exr"));
    tool(xml + " -q --crop 0,5,40,15 -o " + tmp.file("overlap.exr"));
    tool(xml + " -q -o " + tmp.file("plain.exr"));
    const std::string out = tmp.file("merged.png");
    const auto refused = [&](const std::string& parts, const std::string& expected) {
        const auto r = tool("--merge " + parts + " -o " + out, 2);
        EXPECT_NE(r.stderrText.find(expected), std::string::npos) << r.stderrText;
        EXPECT_FALSE(std::filesystem::exists(out));
    };
    const std::string p0 = tmp.file("p0.exr"), p1 = tmp.file("p1.exr"), p2 = tmp.file("p2.exr");
    refused(p0 + " " + p2, "the 2 parts do not cover pixel (0, 10) nor 399 other pixels");
    refused(p0 + " " + p1 + " " + tmp.file("seed7.exr"),
            "seed7.exr: a part of another render than " + p0);
    refused(p0 + " " + tmp.file("overlap.exr") + " " + p1 + " " + p2,
            "overlap.exr: overlaps the part " + p0 + " at pixel (0, 5)");
    refused(tmp.file("plain.exr"), "plain.exr: not a part of a render");
    refused(tmp.file("none.exr"), "none.exr");
    // A part that lost a pass, and one placed outside its image.
    io::ExrChannels exr = io::readExr(p1);
    Image image(exr.width, exr.height);
    for (std::size_t i = 0; i < exr.channels.at("R").size(); ++i)
        for (int c = 0; c < 3; ++c)
            image.rgb[3 * i + c] = exr.channels.at(std::string(1, "RGB"[c]))[i];
    io::writeExr(image, {}, tmp.file("bare.exr"), false, &exr.placement);
    refused(p0 + " " + tmp.file("bare.exr") + " " + p2,
            "bare.exr: expected the channel albedo.R that every part of a render holds");
    io::ExrPlacement outside = exr.placement;
    outside.window = {30, 25, 70, 35};
    io::writeExr(image, {}, tmp.file("outside.exr"), false, &outside);
    refused(p0 + " " + tmp.file("outside.exr"),
            "outside.exr: its data window lies outside its display window");
    tool("--merge " + p0 + " " + p1 + " " + p2 + " -o " + out);  // and all three merge
}

// Values no render writes, forged into a part: refused naming the channel and the pixel,
// before any conversion (a sample count of NaN or 1e30 does not fit a uint32); settings
// and windows no render has: refused from the headers, before the image is allocated.
TEST_F(Parts, ForgedPartsAreRefusedBeforeTheirValuesAreUsed) {
    const std::string xml = sceneFile(kMonteCarlo);
    const std::string p0 = tmp.file("p0.exr"), p1 = tmp.file("p1.exr"), out = tmp.file("m.png");
    tool(xml + " -q --tile 0/2 -o " + p0);
    tool(xml + " -q --tile 1/2 -o " + p1);
    const io::ExrChannels good = io::readExr(p1), good0 = io::readExr(p0);
    const auto refused = [&](const std::string& channel, float value, const std::string& expected) {
        io::ExrChannels exr = good;
        exr.channels.at(channel)[5] = value;
        writeForged(exr, tmp.file("forged.exr"));
        const auto r = tool("--merge " + p0 + " " + tmp.file("forged.exr") + " -o " + out, 2);
        EXPECT_EQ(r.stderrText, "bde-render: error: " + tmp.file("forged.exr") + ": channel " +
                                    channel + ": pixel (5, 0) of the part is " + expected + "\n");
        EXPECT_FALSE(std::filesystem::exists(out));
    };
    refused("samples.V", NAN, "nan, expected a finite number");
    refused("samples.V", -1, "-1, expected a whole number of samples");
    refused("samples.V", 1e30f, "1e+30, expected a whole number of samples");
    refused("samples.V", 2.5f, "2.5, expected a whole number of samples");
    refused("R", NAN, "nan, expected a finite radiance of 0 or more");
    refused("G", -0.5f, "-0.5, expected a finite radiance of 0 or more");
    refused("albedo.R", INFINITY, "inf, expected a finite number");
    refused("variance.V", -1, "-1, expected a variance of 0 or more");
    // Both parts' headers changed alike (keeping their data windows), or only the second's.
    const auto refusedHeader = [&](const io::ExrPlacement& placement, const std::string& expected,
                                   bool both = true) {
        io::ExrChannels exr = good, exr0 = good0;
        exr.placement = placement;
        PixelRect window0 = exr0.placement.window;
        exr0.placement = placement;
        exr0.placement.window = window0;
        writeForged(exr, tmp.file("forged.exr"));
        writeForged(exr0, tmp.file("forged0.exr"));
        const auto r = tool("--merge " + (both ? tmp.file("forged0.exr") + " " : "") +
                                tmp.file("forged.exr") + " -o " + out,
                            2);
        EXPECT_NE(r.stderrText.find(expected), std::string::npos) << r.stderrText;
        EXPECT_FALSE(std::filesystem::exists(out));
    };
    io::ExrPlacement bogus = good.placement;
    bogus.attributes["bde.passes"] = "bogus,albedo";
    refusedHeader(bogus,
                  "the parts' bde.passes attribute names the pass 'bogus', expected some of "
                  "albedo,normal,depth,samples,variance,emission,noisy");
    io::ExrPlacement huge = good.placement;
    huge.width = huge.height = 30000;
    refusedHeader(huge,
                  "its display window is 30000 x 30000, expected a render's 1 to 16384 "
                  "pixels a side");
    io::ExrPlacement alone = good.placement;  // one part of a display window 4 times larger
    alone.width *= 2;
    alone.height *= 2;
    refusedHeader(alone, "the 1 parts do not cover pixel (0, 0)", false);
}

// A part whose header claims a data window that its bytes cannot hold (here, a file of
// 4096 x 4096 pixels cut to its first 8 kB) is refused before the window is allocated.
TEST_F(Parts, AWindowTheFileCannotHoldIsRefusedBeforeItIsAllocated) {
    io::ExrChannels big;
    big.width = big.height = 4096;
    big.placement = {4096, 4096, {0, 0, 4096, 4096}, {}};
    big.channels["R"].assign(std::size_t(4096) * 4096, 0.25f);
    const std::string path = tmp.file("big.exr");
    writeForged(big, path);
    test::writeText(path, bytesOf(path).substr(0, 8192));
    try {
        io::readExr(path);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("dataWindow: its 16777216 pixels need 67108864 "
                                             "bytes, more than a file of 8192 bytes holds"),
                  std::string::npos)
            << e.what();
    }
    // The whole file reads: what a file can hold is read.
    writeForged(big, path);
    EXPECT_EQ(io::readExr(path).channels.at("R").back(), 0.25f);
}

// A window the file can hold whose block of lines, as its compression decodes them (DWAB:
// 256 at once), it cannot: a forged window 400000 pixels wide and one high, of 1.6 MB,
// in a file of a few hundred bytes, would have OpenEXR allocate 410 MB before a pixel.
TEST_F(Parts, ABlockOfLinesTheFileCannotHoldIsRefusedBeforeItIsAllocated) {
    const std::string path = tmp.file("wide.exr");
    Imf::Header header(2, 1);
    header.compression() = Imf::DWAB_COMPRESSION;
    writeTwoPixels(header, path);
    ASSERT_EQ(io::readExr(path).channels.at("R")[1], 0.25f);
    std::string bytes = bytesOf(path);
    for (const std::string window : {"dataWindow", "displayWindow"}) {
        const std::size_t at = bytes.find(window + std::string("\0box2i\0", 7));
        ASSERT_NE(at, std::string::npos);
        const std::int32_t xMax = 399999;
        std::memcpy(&bytes[at + window.size() + 7 + 4 + 8], &xMax, 4);  // max.x of min, max
    }
    test::writeText(path, bytes);
    try {
        io::readExr(path);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("dataWindow: one block it decodes at once (lines "
                                             "or a tile): its 102400000 pixels need 409600000 "
                                             "bytes, more than a file of " +
                                             std::to_string(bytes.size()) + " bytes holds"),
                  std::string::npos)
            << e.what();
    }
}

// OpenEXR reads a known type by its layout, whatever size the attribute declares, and
// allocates a preview's pixels and a string vector's strings as claimed: a header whose
// sizes and values disagree is refused, naming the attribute and the offset of its size,
// before OpenEXR reads it (the first such input put a 1.9 GB attribute after a channel
// list claiming more bytes than its channels take).
TEST_F(Parts, HeaderAttributesWhoseSizesDisagreeWithTheirValuesAreRefused) {
    const std::string path = tmp.file("attributes.exr");
    Imf::Header header(2, 1);
    header.setPreviewImage(Imf::PreviewImage(2, 1));
    header.insert("names", Imf::StringVectorAttribute({"one", "two"}));
    writeTwoPixels(header, path);
    const std::string good = bytesOf(path);
    ASSERT_EQ(io::readExr(path).channels.at("R")[1], 0.25f);
    // The offset of the 4-byte size of attribute `name` of `type`.
    const auto sizeAt = [&](const std::string& name, const std::string& type) {
        const std::size_t at = good.find(name + '\0' + type + '\0');
        EXPECT_NE(at, std::string::npos) << name;
        return at + name.size() + type.size() + 2;
    };
    // `bytes` written as the file: readExr refuses it with `expected` in its message.
    const auto refusedBytes = [&](const std::string& bytes, const std::string& expected) {
        test::writeText(path, bytes);
        try {
            io::readExr(path);
            ADD_FAILURE() << "no error for " << expected;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
        }
    };
    // The good file with the 4 bytes at `at` made `value`.
    const auto refused = [&](std::size_t at, std::int32_t value, const std::string& expected) {
        std::string bytes = good;
        std::memcpy(&bytes[at], &value, 4);
        refusedBytes(bytes, expected);
    };
    const std::size_t box = sizeAt("dataWindow", "box2i"), list = sizeAt("channels", "chlist");
    refused(box, 20,
            "byte " + std::to_string(box) +
                ": dataWindow: the header attribute of type box2i claims 20 bytes, its "
                "value takes 16");
    refused(list, 36,
            "channels: the header attribute of type chlist claims 36 bytes, its value "
            "takes 19");
    // A preview 65535 pixels wide (its width follows the size) in a value of 16 bytes.
    const std::size_t preview = sizeAt("preview", "preview");
    refused(preview + 4, 65535, "preview: the header attribute of type preview claims 16 bytes");
    // A string of 1 GB in a string vector of 14 bytes.
    const std::size_t names = sizeAt("names", "stringvector");
    refused(names + 4, 1 << 30,
            "names: the header attribute of type stringvector claims 14 bytes, its value takes "
            "more than that");
    refused(names, -1, "names: the header attribute claims -1 bytes");
    // An idmanifest, which Debian's OpenEXR 3.1 reads 4 bytes past (here the string
    // vector's type renamed), and a multi-part file (the version's flag 0x1000).
    std::string manifest = good;
    manifest.replace(manifest.find("stringvector"), 12, "idmanifest");
    refusedBytes(manifest,
                 "names: an idmanifest attribute, which this OpenEXR (3.1) reads past "
                 "its value: expected none");
    std::string parts = good;
    parts[5] = char(parts[5] | 0x10);
    refusedBytes(parts, "a multi-part OpenEXR file: expected one part");
}

// The scene file alone does not make a render: a part rendered after a cloud it reads
// changed is a part of another render, even with the same scene file and settings.
TEST_F(Parts, APartRenderedFromAChangedCloudIsOfAnotherRender) {
    const std::string xml = sceneFile(kMonteCarlo);
    const std::string p0 = tmp.file("p0.exr"), p1 = tmp.file("p1.exr");
    tool(xml + " -q --tile 0/2 -o " + p0);
    // One normal turned a little; the scene file and the settings are the same.
    std::string right = bytesOf(tmp.file("right.xyz"));
    right.replace(right.find("0 0 1\n"), 6, "0 0.1 1\n");
    test::writeText(tmp.file("right.xyz"), right);
    tool(xml + " -q --tile 1/2 -o " + p1);
    const std::string out = tmp.file("merged.png");
    const auto r = tool("--merge " + p0 + " " + p1 + " -o " + out, 2);
    EXPECT_NE(r.stderrText.find("p1.exr: a part of another render than " + p0), std::string::npos)
        << r.stderrText;
    EXPECT_FALSE(std::filesystem::exists(out));
}

// Whatever the scene reads beside its clouds' points changes the image too, so each makes
// another render: a light file's lights, a cloud's per-point radii, a BDE cloud's own
// materials and transforms.
TEST_F(Parts, APartRenderedAfterALightFileRadiiOrACloudsMaterialsChangedIsOfAnotherRender) {
    const std::string bde =
        "2\nfields x y z nx ny nz radius\nobject patch\n"
        "material diffuse 0.7 0.2 0.2\npoints 2\n0.2 0.2 0.01 0 0 1 0.05\n0.3 0.2 0.01 0 0 1 "
        "0.05\n";
    const std::vector<std::pair<std::string, std::string>> changes = {
        {"lights.txt", "0.5 0 1 1 1 1\n"},
        {"patch.bde", bde},  // the radii, then the material, changed below
        {"patch.bde", bde},
    };
    const std::vector<std::pair<std::string, std::string>> edits = {
        {"0.5 0 1 1 1 1", "0.5 0 1 2 2 2"},
        {"0.3 0.2 0.01 0 0 1 0.05", "0.3 0.2 0.01 0 0 1 0.06"},
        {"diffuse 0.7 0.2 0.2", "diffuse 0.7 0.2 0.3"},
    };
    for (std::size_t k = 0; k < changes.size(); ++k) {
        SCOPED_TRACE(edits[k].second);
        test::writeText(tmp.file("lights.txt"), changes[0].second);
        test::writeText(tmp.file("patch.bde"), bde);
        std::string xml = scene(kMonteCarlo);
        xml.replace(xml.find("</scene>"), 8,
                    R"(<data l_path="lights.txt"/><object path="patch.bde"/></scene>)");
        test::writeText(tmp.file("scene.xml"), xml);
        const std::string p0 = tmp.file("p0.exr"), p1 = tmp.file("p1.exr");
        tool(tmp.file("scene.xml") + " -q --tile 0/2 -o " + p0);
        std::string changed = changes[k].second;
        changed.replace(changed.find(edits[k].first), edits[k].first.size(), edits[k].second);
        test::writeText(tmp.file(changes[k].first), changed);
        tool(tmp.file("scene.xml") + " -q --tile 1/2 -o " + p1);
        const auto r = tool("--merge " + p0 + " " + p1 + " -o " + tmp.file("merged.png"), 2);
        EXPECT_NE(r.stderrText.find("p1.exr: a part of another render than " + p0),
                  std::string::npos)
            << r.stderrText;
        // Unchanged, the same parts merge.
        test::writeText(tmp.file(changes[k].first), changes[k].second);
        tool(tmp.file("scene.xml") + " -q --tile 1/2 -o " + p1);
        tool("--merge -q " + p0 + " " + p1 + " -o " + tmp.file("merged.png"));
    }
}

// The exr_part fuzz target's kept inputs and seeds through the tool itself: each merges,
// or is refused with exit 2 in one error line, and nothing is written then.
TEST_F(Parts, EveryKeptPartIsMergedOrRefusedInOneLine) {
    std::size_t inputs = 0;
    for (const char* kind : {"regressions", "seeds"}) {
        const std::filesystem::path folder =
            std::filesystem::path(BDE_TEST_FUZZ_DIR) / kind / "exr_part";
        if (!std::filesystem::exists(folder)) continue;
        for (const auto& file : std::filesystem::directory_iterator(folder)) {
            SCOPED_TRACE(file.path().string());
            const std::string out = tmp.file("merged.exr");
            const auto r =
                test::run(kRender + " --merge -q " + file.path().string() + " -o " + out);
            EXPECT_TRUE(r.exitCode == 0 || r.exitCode == 2) << r.exitCode << r.stderrText;
            if (r.exitCode == 2) {
                EXPECT_EQ(std::count(r.stderrText.begin(), r.stderrText.end(), '\n'), 1)
                    << r.stderrText;
                EXPECT_EQ(r.stderrText.rfind("bde-render: error: ", 0), 0u) << r.stderrText;
                EXPECT_FALSE(std::filesystem::exists(out));
            }
            std::filesystem::remove(out);
            ++inputs;
        }
    }
    EXPECT_GE(inputs, 3u);
}

TEST_F(Parts, BadTilesAndCropsAreUsageErrors) {
    const std::string xml = sceneFile(kMonteCarlo), part = " -o " + tmp.file("part.exr");
    const auto refused = [&](const std::string& args, const std::string& expected) {
        const auto r = tool(xml + " " + args, 1);
        EXPECT_NE(r.stderrText.find(expected), std::string::npos) << args << ": " << r.stderrText;
        EXPECT_FALSE(std::filesystem::exists(tmp.file("part.exr")));
    };
    refused("--tile 3/3" + part, "--tile 3/3: expected I/N with 0 <= I < N");
    refused("--tile 1" + part, "--tile 1: expected I/N");
    refused("--tile 0/31" + part, "expected at most 30 parts");
    refused("--crop 1,2,3" + part, "--crop 1,2,3: expected x0,y0,x1,y1");
    refused("--crop 0,0,41,5" + part, "expected x0,y0,x1,y1 with 0 <= x0 < x1 <= 40");
    refused("--tile 0/2 -o " + tmp.file("part.png"), "goes into an .exr file");
    refused("--tile 0/2 --crop 0,0,4,4" + part, "expected --crop or --tile, not both");
    const auto r = tool("--merge -o " + tmp.file("m.png"), 1);
    EXPECT_NE(r.stderrText.find("--merge: expected the parts' .exr files"), std::string::npos)
        << r.stderrText;
}

TEST_F(Parts, AFrameOfACameraPathIsTheStillRenderOfItsInterpolatedCamera) {
    const std::string still = scene(R"(illumination="hard")");
    const std::string camera =
        still.substr(still.find("<camera"), still.find("/>") + 2 - still.find("<camera"));
    std::string path = still;
    path.replace(
        path.find(camera), camera.size(),
        R"(<camera frame="0" p_x="0.25" p_y="-1.5" p_z="0.75" d_x="0" d_y="0" d_z="0" up_x="0" up_y="0" up_z="1" angle_y="50"/>
                    <camera frame="4" p_x="-0.25" p_z="1.25" angle_y="70"/>)");
    std::string middle = still;
    middle.replace(
        middle.find(camera), camera.size(),
        R"(<camera p_x="0" p_y="-1.5" p_z="1" d_x="0" d_y="0" d_z="0" up_x="0" up_y="0" up_z="1" angle_y="60"/>)");
    test::writeText(tmp.file("path.xml"), path);
    test::writeText(tmp.file("middle.xml"), middle);
    tool(tmp.file("path.xml") + " -q --frame 2 -o " + tmp.file("frame_###.png"));
    tool(tmp.file("middle.xml") + " -q -o " + tmp.file("middle.png"));
    EXPECT_EQ(bytesOf(tmp.file("frame_002.png")), bytesOf(tmp.file("middle.png")));
    tool(tmp.file("path.xml") + " -q --frame 4 -o " + tmp.file("frame#.png"));
    EXPECT_TRUE(std::filesystem::exists(tmp.file("frame4.png")));
    const auto refused = [&](const std::string& args, const std::string& expected) {
        const auto r = tool(args + " -o " + tmp.file("refused.png"), 1);
        EXPECT_NE(r.stderrText.find(expected), std::string::npos) << args << ": " << r.stderrText;
        EXPECT_FALSE(std::filesystem::exists(tmp.file("refused.png")));
    };
    refused(tmp.file("path.xml"),
            "the camera moves from frame 0 to 4 (a camera path): give --frame F");
    refused(tmp.file("path.xml") + " --frame 5", "frame 5: the camera path runs from frame 0 to 4");
    refused(tmp.file("middle.xml") + " --frame 1", "has no camera path");
}

}  // namespace
}  // namespace bde::render
