// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/io/scene_xml.h"

#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>

#include "bde/core/error.h"
#include "bde/core/image.h"
#include "bde/core/limits.h"
#include "bde/io/file_util.h"

#include "text_scanner.h"

namespace bde::io {

namespace {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLElement;

class SceneParser {
  public:
    SceneParser(std::string file, bool strict) : file_(std::move(file)), strict_(strict) {}

    [[noreturn]] void fail(const XMLElement* e, const std::string& field,
                           const std::string& what) const {
        throw InputError(ErrorLocation{file_, e ? long(e->GetLineNum()) : -1, -1, field}, what);
    }
    void unknown(SceneDesc& scene, const XMLElement* e, const std::string& field,
                 const std::string& what) const {
        if (strict_) fail(e, field, what);
        scene.warnings.push_back(formatLocation({file_, long(e->GetLineNum()), -1, field}) + ": " +
                                 what + " (ignored: strict=\"false\")");
    }

    // ---- attribute values
    float number(const XMLElement* e, const XMLAttribute* a) const {
        std::string_view v = trim(a->Value());
        float x;
        auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
        if (ec != std::errc() || p != v.data() + v.size() || !std::isfinite(x))
            fail(e, field(e, a), "expected a number, found '" + std::string(a->Value()) + "'");
        return x;
    }
    float positive(const XMLElement* e, const XMLAttribute* a) const {
        float x = number(e, a);
        if (!(x > 0))
            fail(e, field(e, a),
                 "expected a positive number, found '" + std::string(a->Value()) + "'");
        return x;
    }
    float nonNegative(const XMLElement* e, const XMLAttribute* a) const {
        float x = number(e, a);
        if (x < 0)
            fail(e, field(e, a),
                 "expected zero or a positive number, found '" + std::string(a->Value()) + "'");
        return x;
    }
    long long integer(const XMLElement* e, const XMLAttribute* a, long long lo,
                      long long hi) const {
        std::string_view v = trim(a->Value());
        long long x;
        auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
        if (ec != std::errc() || p != v.data() + v.size() || x < lo || x > hi)
            fail(e, field(e, a),
                 "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                     "], found '" + std::string(a->Value()) + "'");
        return x;
    }
    bool boolean(const XMLElement* e, const XMLAttribute* a) const {
        std::string v(trim(a->Value()));
        if (v == "true" || v == "1") return true;
        if (v == "false" || v == "0") return false;
        fail(e, field(e, a), "expected true or false, found '" + v + "'");
    }
    Eigen::Vector3f triple(const XMLElement* e, const XMLAttribute* a) const {
        detail::TextScanner text(a->Value(), file_, e->GetLineNum());
        Eigen::Vector3f v;
        for (int k = 0; k < 3; ++k)
            if (!text.tryNumber(v[k]) || !std::isfinite(v[k]))
                fail(e, field(e, a),
                     "expected three numbers, found '" + std::string(a->Value()) + "'");
        if (!text.atLineEnd())
            fail(e, field(e, a), "expected three numbers, found '" + std::string(a->Value()) + "'");
        return v;
    }
    std::string choice(const XMLElement* e, const XMLAttribute* a,
                       std::initializer_list<const char*> options) const {
        std::string v(trim(a->Value())), list;
        for (const char* o : options) {
            if (v == o) return v;
            list += (list.empty() ? "" : ", ") + std::string(o);
        }
        fail(e, field(e, a), "expected one of " + list + ", found '" + v + "'");
    }
    // A space-separated list of names, each one of `options`, none twice.
    std::vector<std::string> choices(const XMLElement* e, const XMLAttribute* a,
                                     const std::vector<std::string>& options) const {
        std::vector<std::string> out;
        std::string list;
        for (const std::string& o : options) list += (list.empty() ? "" : " ") + o;
        std::istringstream words{std::string(a->Value())};
        for (std::string w; words >> w;) {
            if (std::find(options.begin(), options.end(), w) == options.end())
                fail(e, field(e, a), "'" + w + "': expected names among " + list);
            if (std::find(out.begin(), out.end(), w) != out.end())
                fail(e, field(e, a), "'" + w + "' is named twice");
            out.push_back(w);
        }
        return out;
    }
    std::string path(const XMLElement* e, const XMLAttribute* a, bool mustExist) const {
        std::string v(a->Value());
        if (v.empty()) fail(e, field(e, a), "expected a file path");
        if (v == "-") {
            if (stdinTaken_)
                fail(e, field(e, a), "standard input can be read once: only one cloud can be -");
            stdinTaken_ = true;
            return v;
        }
        std::filesystem::path p(v);
        if (p.is_relative())
            p = (std::filesystem::path(file_).parent_path() / p).lexically_normal();
        std::error_code ec;
        if (mustExist && std::filesystem::is_directory(p, ec))
            fail(e, field(e, a), "'" + p.string() + "' is a directory, expected a cloud file");
        if (mustExist && !std::filesystem::exists(p, ec))
            fail(e, field(e, a), "cannot open '" + p.string() + "': no such file");
        return p.string();
    }

    /// Calls handler(attribute) for each attribute, which returns false for unknown names.
    void attributes(SceneDesc& scene, const XMLElement* e,
                    const std::function<bool(const XMLAttribute*)>& handler,
                    const char* expected) const {
        for (const XMLAttribute* a = e->FirstAttribute(); a; a = a->Next())
            if (!handler(a))
                unknown(scene, e, field(e, a),
                        std::string("unknown attribute, expected ") + expected);
    }

    static std::string field(const XMLElement* e, const XMLAttribute* a) {
        return std::string(e->Name()) + " " + a->Name();
    }

  private:
    static std::string_view trim(const char* s) {
        std::string_view v(s);
        while (!v.empty() && std::isspace(static_cast<unsigned char>(v.front())))
            v.remove_prefix(1);
        while (!v.empty() && std::isspace(static_cast<unsigned char>(v.back()))) v.remove_suffix(1);
        return v;
    }

    std::string file_;
    mutable bool stdinTaken_ = false;  // a path "-" was given: stdin is read once
    bool strict_;
};

void readMaterial(const SceneParser& p, SceneDesc& scene, const XMLElement* e, Material& m,
                  bool& diffuseGiven) {
    p.attributes(
        scene, e,
        [&](const XMLAttribute* a) {
            std::string n = a->Name();
            if (n == "ambient")
                m.ambient = p.triple(e, a);
            else if (n == "diffuse")
                m.diffuse = p.triple(e, a), diffuseGiven = true;
            else if (n == "specular")
                m.specular = p.triple(e, a);
            else if (n == "phong")
                m.phong = p.nonNegative(e, a);
            else if (n == "emission")
                m.emission = p.triple(e, a);
            else
                return false;
            return true;
        },
        "ambient, diffuse, specular, phong or emission");
    for (const char* n : {"ambient", "diffuse", "specular"}) {
        const Eigen::Vector3f& v = std::string(n) == "ambient"   ? m.ambient
                                   : std::string(n) == "diffuse" ? m.diffuse
                                                                 : m.specular;
        if ((v.array() < 0).any() || (v.array() > 1).any())
            p.fail(e, std::string("material ") + n, "expected values in [0, 1]");
    }
}

// One <camera> into `c` (which holds the defaults, or the previous key of a path); its
// frame="F" into `frame`.
void readCamera(const SceneParser& p, SceneDesc& scene, const XMLElement* e, CameraDesc& c,
                std::optional<int>& frame) {
    p.attributes(
        scene, e,
        [&](const XMLAttribute* a) {
            std::string n = a->Name();
            static const std::map<std::string, std::pair<int, int>> coords = {
                {"p_x", {0, 0}},  {"p_y", {0, 1}},  {"p_z", {0, 2}},
                {"d_x", {1, 0}},  {"d_y", {1, 1}},  {"d_z", {1, 2}},
                {"up_x", {2, 0}}, {"up_y", {2, 1}}, {"up_z", {2, 2}}};
            auto it = coords.find(n);
            if (it != coords.end()) {
                Eigen::Vector3f* v[3] = {&c.position, &c.lookAt, &c.up};
                (*v[it->second.first])[it->second.second] = p.number(e, a);
            } else if (n == "hither")
                c.hither = p.nonNegative(e, a);
            else if (n == "yon")
                c.yon = p.positive(e, a);
            else if (n == "angle_x")
                c.angleX = p.positive(e, a);
            else if (n == "angle_y")
                c.angleY = p.positive(e, a);
            else if (n == "model")
                c.model = p.choice(e, a, {"perspective", "orthographic"}) == "perspective"
                              ? CameraDesc::Model::Perspective
                              : CameraDesc::Model::Orthographic;
            else if (n == "ortho_width")
                c.orthoWidth = p.positive(e, a);
            else if (n == "shift_x" || n == "shift_y")
                c.shift[n == "shift_y"] = p.number(e, a);
            else if (n == "auto")
                c.automatic = p.choice(e, a, {"true", "false"}) == "true";
            else if (n == "frame")
                frame = int(p.integer(e, a, 0, 1000000000));
            else
                return false;
            return true;
        },
        "p_x p_y p_z d_x d_y d_z up_x up_y up_z hither yon angle_x angle_y model ortho_width "
        "shift_x shift_y auto frame");
    if (c.angleX && *c.angleX >= 180)
        p.fail(e, "camera angle_x", "expected a field of view below 180 degrees");
    if (c.angleY && *c.angleY >= 180)
        p.fail(e, "camera angle_y", "expected a field of view below 180 degrees");
    if (!(c.yon > c.hither)) p.fail(e, "camera yon", "expected yon beyond hither");
    if (!(c.lookAt - c.position).allFinite())
        p.fail(e, "camera d_x",
               "the view direction overflows float (the position and the point looked at are "
               "too far apart)");
    if ((c.lookAt - c.position).norm() == 0)
        p.fail(e, "camera d_x", "the point looked at equals the position");
    if (c.up.cross(c.lookAt - c.position).norm() == 0)
        p.fail(e, "camera up_x", "the up vector is parallel to the view");
}

// Every <camera>: one still camera, or the keys of a camera path (each with frame="F",
// in increasing order; a key's attributes default to the previous key's).
void readCameras(const SceneParser& p, SceneDesc& scene, const std::vector<const XMLElement*>& es) {
    CameraDesc c;
    for (const XMLElement* e : es) {
        std::optional<int> frame;
        readCamera(p, scene, e, c, frame);
        if (es.size() > 1 && !frame)
            p.fail(e, "camera frame",
                   "expected frame=\"F\" on every <camera> of a camera path (or one <camera>)");
        if (frame && c.automatic)
            p.fail(e, "camera auto", "a key of a camera path cannot be framed automatically");
        if (frame && !scene.cameraPath.empty() && *frame <= scene.cameraPath.back().frame)
            p.fail(e, "camera frame",
                   "expected frames in increasing order, after frame " +
                       std::to_string(scene.cameraPath.back().frame));
        if (frame && !scene.cameraPath.empty() && c.model != scene.cameraPath.back().camera.model)
            p.fail(e, "camera model", "expected the same model on every key of a camera path");
        if (frame) scene.cameraPath.push_back({*frame, c});
    }
    scene.camera = scene.cameraPath.empty() ? c : scene.cameraPath.front().camera;
}

// <render>'s attributes in three groups, each true when it knows `a` and has read it.
// The surfels and how rays find them:
bool readSurfelSettings(const SceneParser& p, const XMLElement* e, const XMLAttribute* a,
                        RenderSettings& r) {
    const std::string n = a->Name();
    if (n == "surfel")
        r.surfel =
            p.choice(e, a, {"disc", "sphere"}) == "disc" ? SurfelShape::Disc : SurfelShape::Sphere;
    else if (n == "surfel_radius") {
        if (std::string(a->Value()) == "auto")
            r.surfelRadius.reset();
        else
            r.surfelRadius = p.positive(e, a);
    } else if (n == "normal_est")
        r.normalEstimation = p.boolean(e, a);
    else if (n == "est_accel")
        r.estimationAccelerated = p.boolean(e, a);
    else if (n == "r_func")
        r.weightExponent = p.nonNegative(e, a);
    else if (n == "max_dist")
        r.maxDistance = p.nonNegative(e, a);
    else if (n == "min_dist")
        r.minDistance = p.nonNegative(e, a);
    else if (n == "kd_accel") {  // false: no tree, whatever `accelerator` says
        if (!p.boolean(e, a)) r.accelerator = RenderSettings::Accelerator::None;
    } else if (n == "accelerator") {
        const bool bvh = p.choice(e, a, {"kdtree", "bvh"}) == "bvh";
        if (r.accelerator != RenderSettings::Accelerator::None)
            r.accelerator =
                bvh ? RenderSettings::Accelerator::Bvh : RenderSettings::Accelerator::KdTree;
    } else if (n == "kd_nodes")
        r.kdNodes = int(p.integer(e, a, 1, 1 << 20));
    else
        return false;
    return true;
}

// The light transport and its sampling:
bool readTransportSettings(const SceneParser& p, const XMLElement* e, const XMLAttribute* a,
                           RenderSettings& r) {
    const std::string n = a->Name();
    if (n == "illumination") {
        const std::string v = p.choice(e, a, {"unlit", "hard", "montecarlo"});
        r.illumination = v == "unlit"  ? RenderSettings::Illumination::Unlit
                         : v == "hard" ? RenderSettings::Illumination::Hard
                                       : RenderSettings::Illumination::MonteCarlo;
    } else if (n == "samples")
        r.samples = int(p.integer(e, a, 1, kMaxSamples));
    else if (n == "sampler") {
        const std::string v = p.choice(e, a, {"random", "deterministic", "qmc"});
        r.sampler = v == "random"          ? RenderSettings::Sampler::Random
                    : v == "deterministic" ? RenderSettings::Sampler::Deterministic
                                           : RenderSettings::Sampler::Qmc;
    } else if (n == "max_depth")
        r.maxDepth = int(p.integer(e, a, 0, 1000));
    else if (n == "seed")
        r.seed = std::uint64_t(p.integer(e, a, 0, (1LL << 62)));
    else if (n == "ambient")
        r.ambient = p.triple(e, a);
    else if (n == "roulette")
        r.roulette = p.boolean(e, a);
    else if (n == "sample_emitters")
        r.sampleEmitters = p.boolean(e, a);
    else if (n == "importance")
        r.importance = p.boolean(e, a);
    else if (n == "adaptive")
        r.adaptive = p.boolean(e, a);
    else if (n == "noise_threshold")
        r.noiseThreshold = p.positive(e, a);
    else if (n == "min_samples")
        r.minSamples = int(p.integer(e, a, 1, kMaxSamples));
    else
        return false;
    return true;
}

// The image and what is written:
bool readImageSettings(const SceneParser& p, const XMLElement* e, const XMLAttribute* a,
                       RenderSettings& r) {
    const std::string n = a->Name();
    if (n == "width")
        r.width = int(p.integer(e, a, 1, 16384));
    else if (n == "height")
        r.height = int(p.integer(e, a, 1, 16384));
    else if (n == "AA")
        r.antialias = p.boolean(e, a);
    else if (n == "exposure")
        r.exposure = p.positive(e, a);
    else if (n == "threads")
        r.threads = int(p.integer(e, a, 0, kMaxThreads));
    else if (n == "denoise")
        r.denoise = p.boolean(e, a);
    else if (n == "passes")
        r.passes = p.choices(e, a, passNames());
    else if (n == "exr_half")
        r.exrHalf = p.boolean(e, a);
    else if (n == "blend")
        r.blend = p.boolean(e, a);
    else if (n == "output")
        r.output = p.path(e, a, false);
    else
        return false;
    return true;
}

void readRender(const SceneParser& p, SceneDesc& scene, const XMLElement* e) {
    RenderSettings& r = scene.render;
    p.attributes(
        scene, e,
        [&](const XMLAttribute* a) {
            return readSurfelSettings(p, e, a, r) || readTransportSettings(p, e, a, r) ||
                   readImageSettings(p, e, a, r);
        },
        "width height surfel surfel_radius AA normal_est est_accel r_func max_dist min_dist "
        "kd_accel accelerator kd_nodes illumination samples sampler max_depth seed ambient "
        "exposure threads roulette sample_emitters importance adaptive noise_threshold "
        "min_samples denoise passes exr_half blend output");
}

void readData(const SceneParser& p, SceneDesc& scene, const XMLElement* e,
              std::optional<SceneObjectDesc>& data) {
    p.attributes(
        scene, e,
        [&](const XMLAttribute* a) {
            const std::string n = a->Name();
            if (n == "d_path")
                data =
                    SceneObjectDesc{p.path(e, a, true), {}, std::nullopt, false, e->GetLineNum()};
            else if (n == "l_path")
                for (const PointLight& l : readLightFile(p.path(e, a, true)))
                    scene.lights.push_back(l);
            else
                return false;
            return true;
        },
        "d_path or l_path");
}

PointLight readLight(const SceneParser& p, SceneDesc& scene, const XMLElement* e) {
    PointLight l;
    bool hasPosition = false;
    p.attributes(
        scene, e,
        [&](const XMLAttribute* a) {
            const std::string n = a->Name();
            if (n == "position")
                l.position = p.triple(e, a), hasPosition = true;
            else if (n == "intensity")
                l.intensity = p.triple(e, a);
            else
                return false;
            return true;
        },
        "position or intensity");
    if (!hasPosition) p.fail(e, "light position", "expected a position");
    return l;
}

void readTransform(const SceneParser& p, SceneDesc& scene, const XMLElement* e, Transform& t) {
    p.attributes(
        scene, e,
        [&](const XMLAttribute* a) {
            const std::string n = a->Name();
            if (n == "translate")
                t.translate = p.triple(e, a);
            else if (n == "rotate")
                t.rotate = p.triple(e, a);
            else if (n == "scale")
                t.scale = p.triple(e, a);
            else
                return false;
            return true;
        },
        "translate, rotate or scale");
}

SceneObjectDesc readObject(const SceneParser& p, SceneDesc& scene, const XMLElement* e) {
    SceneObjectDesc o;
    o.line = e->GetLineNum();
    p.attributes(
        scene, e,
        [&](const XMLAttribute* a) {
            if (std::string(a->Name()) != "path") return false;
            o.path = p.path(e, a, true);
            return true;
        },
        "path");
    if (o.path.empty()) p.fail(e, "object path", "expected a path");
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
        const std::string child = c->Name();
        if (child == "transform") {
            readTransform(p, scene, c, o.transform);
        } else if (child == "material") {
            o.material = Material{};
            readMaterial(p, scene, c, *o.material, o.diffuseGiven);
        } else {
            p.unknown(scene, c, child,
                      "unknown element in <object>, expected transform or material");
        }
    }
    return o;
}

// The <scene> root and its one attribute, strict (true unless said otherwise).
const XMLElement* sceneRoot(const tinyxml2::XMLDocument& doc, const std::string& path,
                            bool& strict) {
    const XMLElement* root = doc.RootElement();
    if (!root || std::string(root->Name()) != "scene")
        throw InputError(ErrorLocation{path, root ? root->GetLineNum() : -1, -1, ""},
                         "expected a <scene> element");
    strict = true;
    for (const XMLAttribute* a = root->FirstAttribute(); a; a = a->Next()) {
        if (std::string(a->Name()) != "strict")
            throw InputError(
                ErrorLocation{path, root->GetLineNum(), -1, std::string("scene ") + a->Name()},
                "unknown attribute, expected strict");
        strict = SceneParser(path, true).boolean(root, a);
    }
    return root;
}

}  // namespace

std::vector<PointLight> readLightFile(const std::string& path) {
    FileBytes file = readFileOrStdin(path);
    return readLightsFromMemory(file.view(), path);
}

std::vector<PointLight> readLightsFromMemory(std::string_view bytes, const std::string& name) {
    detail::TextScanner text(bytes, name);
    std::vector<PointLight> lights;
    for (;;) {
        text.skipEmptyAndCommentLines();
        if (text.atEnd()) break;
        const std::string field = "light " + std::to_string(lights.size() + 1);
        PointLight l;
        for (int k = 0; k < 3; ++k) l.position[k] = text.finiteNumber<float>(field);
        if (!text.atLineEnd())
            for (int k = 0; k < 3; ++k) l.intensity[k] = text.finiteNumber<float>(field);
        text.expectLineEnd(field);
        lights.push_back(l);
    }
    return lights;
}

SceneDesc readScene(const std::string& path) {
    FileBytes file = readFileOrStdin(path);
    return readSceneFromMemory(file.view(), path);
}

SceneDesc readSceneFromMemory(std::string_view xml, const std::string& path) {
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
        throw InputError(ErrorLocation{path, doc.ErrorLineNum(), -1, ""},
                         // ErrorStr() quotes the file's raw text; the name says what broke.
                         std::string("malformed XML: ") + doc.ErrorName() + " (tinyxml2)");
    bool strict = true;
    const XMLElement* root = sceneRoot(doc, path, strict);
    const SceneParser p(path, strict);
    SceneDesc scene;
    scene.file = path;
    bool sawRender = false, sawData = false, sawMaterial = false;
    std::vector<const XMLElement*> cameras;
    std::optional<SceneObjectDesc> data;
    std::vector<SceneObjectDesc> objects;
    auto once = [&](bool& seen, const XMLElement* e) {
        if (seen)
            p.fail(e, e->Name(), "appears twice; expected one <" + std::string(e->Name()) + ">");
        seen = true;
    };
    for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string name = e->Name();
        if (name == "camera") {
            cameras.push_back(e);
        } else if (name == "render") {
            once(sawRender, e);
            readRender(p, scene, e);
        } else if (name == "material") {
            once(sawMaterial, e);
            readMaterial(p, scene, e, scene.material, scene.materialDiffuseGiven);
        } else if (name == "data") {
            once(sawData, e);
            readData(p, scene, e, data);
        } else if (name == "light") {
            scene.lights.push_back(readLight(p, scene, e));
        } else if (name == "object") {
            objects.push_back(readObject(p, scene, e));
        } else {
            p.unknown(scene, e, name,
                      "unknown element, expected camera, render, data, material, light or object");
        }
    }
    if (cameras.empty())
        scene.camera.automatic = true;  // framed on the surfels by bde-render
    else
        readCameras(p, scene, cameras);
    if (data) scene.objects.push_back(*data);
    scene.objects.insert(scene.objects.end(), objects.begin(), objects.end());
    if (scene.objects.empty())
        throw InputError(inFile(path), "no cloud: expected <data d_path=...> or an <object>");
    return scene;
}

}  // namespace bde::io
