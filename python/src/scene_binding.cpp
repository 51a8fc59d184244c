// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Scenes for Python: the plain-data types of bde/core/scene.h and object.h (cameras,
// render settings, materials, transforms, lights) with the scene XML's attribute names,
// a Scene that holds its objects' clouds (a path to read, or a bde.Cloud in memory), and
// render(), which builds the surfels and traces the image as bde-render does.

#include <charconv>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"
#include "bde/io/image_io.h"
#include "bde/io/scene_clouds.h"
#include "bde/io/scene_xml.h"
#include "bde/render/denoise.h"
#include "bde/render/render_scene.h"
#include "bde/render/renderer.h"

#include "arrays.h"
#include "bindings.h"
#include "progress.h"

namespace bde::python {
namespace {

// The shortest text that reads back as the same float (0.8, not 0.800000011920929).
std::string text(float x) {
    char buffer[32];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
}
std::string text(const Eigen::Vector3f& v) {
    return "(" + text(v.x()) + ", " + text(v.y()) + ", " + text(v.z()) + ")";
}

void bindTransformAndMaterial(py::module_& m) {
    py::class_<Transform>(m, "Transform",
                          "The thesis's object transform: M = T * Rx * Ry * Rz * S (scaled first, "
                          "translated last).")
        .def(py::init(
                 [](const Eigen::Vector3f& t, const Eigen::Vector3f& r, const Eigen::Vector3f& s) {
                     return Transform{t, r, s};
                 }),
             py::arg("translate") = Eigen::Vector3f::Zero().eval(),
             py::arg("rotate") = Eigen::Vector3f::Zero().eval(),
             py::arg("scale") = Eigen::Vector3f::Ones().eval())
        .def_readwrite("translate", &Transform::translate)
        .def_readwrite("rotate", &Transform::rotate, "Radians about x, y and z.")
        .def_readwrite("scale", &Transform::scale)
        .def(
            "matrix", [](const Transform& t) { return Eigen::Matrix4f(t.matrix().matrix()); },
            "The 4 x 4 object-to-world matrix.")
        .def("__repr__", [](const Transform& t) {
            return "bde.Transform(translate=" + text(t.translate) + ", rotate=" + text(t.rotate) +
                   ", scale=" + text(t.scale) + ")";
        });

    py::class_<Material>(
        m, "Material",
        "The thesis's Phong material, linear RGB (docs/scene-xml.md: f = diffuse/pi "
        "+ specular (phong + 8)/(8 pi) max(0, n.h)^phong).")
        .def(py::init([](const Eigen::Vector3f& diffuse, const Eigen::Vector3f& specular,
                         float phong, const Eigen::Vector3f& ambient,
                         const Eigen::Vector3f& emission) {
                 return Material{ambient, diffuse, specular, phong, emission};
             }),
             py::arg("diffuse") = Eigen::Vector3f::Constant(0.8f).eval(),
             py::arg("specular") = Eigen::Vector3f::Zero().eval(), py::arg("phong") = 0.0f,
             py::arg("ambient") = Eigen::Vector3f::Zero().eval(),
             py::arg("emission") = Eigen::Vector3f::Zero().eval())
        .def_readwrite("ambient", &Material::ambient)
        .def_readwrite("diffuse", &Material::diffuse)
        .def_readwrite("specular", &Material::specular)
        .def_readwrite("phong", &Material::phong, "The Phong exponent.")
        .def_readwrite("emission", &Material::emission, "Emitted radiance.")
        .def(py::self == py::self)
        .def("__repr__", [](const Material& x) {
            return "bde.Material(diffuse=" + text(x.diffuse) + ", specular=" + text(x.specular) +
                   ", phong=" + text(x.phong) + ", ambient=" + text(x.ambient) +
                   ", emission=" + text(x.emission) + ")";
        });

    py::class_<CloudObject>(m, "CloudObject", "A named part of a cloud (BDE files' objects).")
        .def(py::init([](std::string name, const Transform& t, const Material& material) {
                 return CloudObject{std::move(name), t, material};
             }),
             py::arg("name"), py::arg("transform") = Transform{}, py::arg("material") = Material{})
        .def_readwrite("name", &CloudObject::name)
        .def_readwrite("transform", &CloudObject::transform)
        .def_readwrite("material", &CloudObject::material);
}

void bindCamera(py::module_& m) {
    py::class_<CameraDesc> camera(m, "Camera", "The scene's <camera> (docs/scene-xml.md).");
    py::enum_<CameraDesc::Model>(camera, "Model")
        .value("perspective", CameraDesc::Model::Perspective)
        .value("orthographic", CameraDesc::Model::Orthographic);
    camera.def(py::init<>())
        .def_readwrite("position", &CameraDesc::position)
        .def_readwrite("look_at", &CameraDesc::lookAt)
        .def_readwrite("up", &CameraDesc::up)
        .def_readwrite("hither", &CameraDesc::hither)
        .def_readwrite("yon", &CameraDesc::yon)
        .def_readwrite("angle_x", &CameraDesc::angleX,
                       "Full horizontal field of view, degrees, or None.")
        .def_readwrite("angle_y", &CameraDesc::angleY,
                       "Full vertical field of view, degrees, or None.")
        .def_readwrite("model", &CameraDesc::model)
        .def_readwrite("ortho_width", &CameraDesc::orthoWidth)
        .def_readwrite("shift", &CameraDesc::shift,
                       "Lens shift (x, y): the image moved by these fractions of its larger "
                       "side, x right and y up (Blender's shift_x, shift_y).")
        .def_readwrite("automatic", &CameraDesc::automatic,
                       "Frame the surfels instead of position / look_at / up (as bde-render "
                       "without <camera>).")
        .def("__repr__", [](const CameraDesc& c) {
            return std::string("bde.Camera(") + (c.automatic ? "automatic, " : "") +
                   "position=" + text(c.position) + ", look_at=" + text(c.lookAt) +
                   ", up=" + text(c.up) + ")";
        });
}

void bindSettingsEnums(py::class_<RenderSettings>& settings) {
    py::enum_<SurfelShape>(settings, "Surfel")
        .value("disc", SurfelShape::Disc)
        .value("sphere", SurfelShape::Sphere);
    py::enum_<RenderSettings::Illumination>(settings, "Illumination")
        .value("unlit", RenderSettings::Illumination::Unlit)
        .value("hard", RenderSettings::Illumination::Hard)
        .value("montecarlo", RenderSettings::Illumination::MonteCarlo);
    py::enum_<RenderSettings::Sampler>(settings, "Sampler")
        .value("random", RenderSettings::Sampler::Random)
        .value("deterministic", RenderSettings::Sampler::Deterministic)
        .value("qmc", RenderSettings::Sampler::Qmc);
    py::enum_<RenderSettings::Accelerator>(settings, "Accelerator")
        .value("kdtree", RenderSettings::Accelerator::KdTree)
        .value("bvh", RenderSettings::Accelerator::Bvh)
        .value("none", RenderSettings::Accelerator::None);
}

void bindSettings(py::module_& m) {
    using R = RenderSettings;
    py::class_<R> settings(m, "RenderSettings",
                           "The scene's <render> element; names as the XML's attributes "
                           "(docs/scene-xml.md).");
    bindSettingsEnums(settings);
    settings.def(py::init<>())
        .def_readwrite("width", &R::width)
        .def_readwrite("height", &R::height)
        .def_readwrite("surfel", &R::surfel)
        .def_readwrite("surfel_radius", &R::surfelRadius, "None: auto, from the neighbour spacing.")
        .def_readwrite("antialias", &R::antialias)
        .def_readwrite("normal_estimation", &R::normalEstimation)
        .def_readwrite("estimation_accelerated", &R::estimationAccelerated)
        .def_readwrite("weight_exponent", &R::weightExponent, "r_func")
        .def_readwrite("max_distance", &R::maxDistance, "max_dist")
        .def_readwrite("min_distance", &R::minDistance, "min_dist")
        .def_property(
            "kd_accel", [](const R& r) { return r.accelerator != R::Accelerator::None; },
            [](R& r, bool tree) {
                if (!tree)
                    r.accelerator = R::Accelerator::None;
                else if (r.accelerator == R::Accelerator::None)
                    r.accelerator = R::Accelerator::Bvh;
            },
            "False: every surfel tested, no tree (accelerator none); True: a tree (the BVH "
            "unless accelerator names the k-d tree).")
        .def_readwrite("accelerator", &R::accelerator)
        .def_readwrite("kd_nodes", &R::kdNodes)
        .def_readwrite("illumination", &R::illumination)
        .def_readwrite("samples", &R::samples)
        .def_readwrite("sampler", &R::sampler)
        .def_readwrite("max_depth", &R::maxDepth)
        .def_readwrite("seed", &R::seed)
        .def_readwrite("ambient", &R::ambient)
        .def_readwrite("exposure", &R::exposure)
        .def_readwrite("threads", &R::threads,
                       "The build and render budget; 0: the caller's, bde.threads().")
        .def_readwrite("roulette", &R::roulette)
        .def_readwrite("sample_emitters", &R::sampleEmitters)
        .def_readwrite("importance", &R::importance)
        .def_readwrite("passes", &R::passes,
                       "Passes to make beside the image: a list among 'albedo', 'normal', "
                       "'depth', 'samples' (assign a whole list).")
        .def_readwrite("exr_half", &R::exrHalf)
        .def_readwrite("adaptive", &R::adaptive)
        .def_readwrite("denoise", &R::denoise)
        .def_readwrite("noise_threshold", &R::noiseThreshold)
        .def_readwrite("min_samples", &R::minSamples)
        .def_readwrite("blend", &R::blend)
        .def_readwrite("output", &R::output);

    py::class_<PointLight>(m, "PointLight", "A point light: position and radiant intensity (W/sr).")
        .def(py::init([](const Eigen::Vector3f& p, const Eigen::Vector3f& i) {
                 return PointLight{p, i};
             }),
             py::arg("position"), py::arg("intensity") = Eigen::Vector3f::Ones().eval())
        .def_readwrite("position", &PointLight::position)
        .def_readwrite("intensity", &PointLight::intensity)
        .def("__repr__", [](const PointLight& l) {
            return "bde.PointLight(" + text(l.position) + ", " + text(l.intensity) + ")";
        });
}

// A scene and, for each of its objects, the cloud to render: a bde.Cloud, or None to read
// the object's path.
struct PythonScene {
    SceneDesc desc;
    std::vector<py::object> clouds;
};

PythonScene newScene() {
    PythonScene s;
    s.desc.camera.automatic = true;  // until a camera is placed
    return s;
}

PythonScene readScene(const std::string& path) {
    PythonScene s;
    s.desc = io::readScene(path);
    s.clouds.assign(s.desc.objects.size(), py::none());
    return s;
}

void addObject(PythonScene& s, const py::object& cloud, const Transform& transform,
               const std::optional<Material>& material, bool pointColors) {
    SceneObjectDesc object;
    const bool inMemory = py::hasattr(cloud, "positions");
    object.path = inMemory ? "<cloud " + std::to_string(s.desc.objects.size()) + ">"
                           : py::cast<std::string>(py::str(cloud));
    object.transform = transform;
    object.material = material;
    object.diffuseGiven = material && !pointColors;
    s.desc.objects.push_back(std::move(object));
    s.clouds.push_back(inMemory ? cloud : py::object(py::none()));
}

void bindSceneClass(py::module_& m) {
    py::class_<SceneObjectDesc>(m, "SceneObject",
                                "One object of a scene: its cloud's path, "
                                "transform and material (None: the scene's).")
        .def_readonly("path", &SceneObjectDesc::path)
        .def_readonly("transform", &SceneObjectDesc::transform)
        .def_readonly("material", &SceneObjectDesc::material)
        .def_readonly("diffuse_given", &SceneObjectDesc::diffuseGiven,
                      "The material's diffuse colour is used even where the cloud has colours.");

    py::class_<PythonScene>(m, "Scene",
                            "A scene to render: camera, render settings, material, lights and "
                            "objects, as the scene XML holds them (docs/scene-xml.md). A new "
                            "Scene frames its surfels automatically until camera.automatic is "
                            "set to False.")
        .def(py::init(&newScene))
        .def_static("read", &readScene,
                    "Reads a scene XML file (relative paths against its folder).", py::arg("path"))
        .def_property_readonly("file", [](const PythonScene& s) { return s.desc.file; })
        .def_property_readonly(
            "camera", [](PythonScene& s) -> CameraDesc& { return s.desc.camera; },
            py::return_value_policy::reference_internal)
        .def_property_readonly(
            "frames",
            [](const PythonScene& s) {
                std::vector<int> frames;
                for (const CameraKey& k : s.desc.cameraPath) frames.push_back(k.frame);
                return frames;
            },
            "The frames of the camera path's keys (<camera frame=\"F\">); empty: one still "
            "camera.")
        .def(
            "set_frame",
            [](PythonScene& s, int frame) {
                if (s.desc.cameraPath.empty())
                    throw UsageError("set_frame: the scene has no camera path");
                s.desc.camera = cameraAtFrame(s.desc.cameraPath, frame);
            },
            "Puts the camera where the camera path has it at `frame` (interpolated between "
            "keys), as bde-render --frame does.",
            py::arg("frame"))
        .def_property_readonly(
            "render", [](PythonScene& s) -> RenderSettings& { return s.desc.render; },
            py::return_value_policy::reference_internal, "The <render> settings.")
        .def_property_readonly(
            "material", [](PythonScene& s) -> Material& { return s.desc.material; },
            py::return_value_policy::reference_internal, "The material of objects that give none.")
        .def_property(
            "lights", [](const PythonScene& s) { return s.desc.lights; },
            [](PythonScene& s, std::vector<PointLight> lights) {
                s.desc.lights = std::move(lights);
            },
            "The point lights (a copy: assign a whole list to change them, or use add_light).")
        .def(
            "add_light",
            [](PythonScene& s, const Eigen::Vector3f& p, const Eigen::Vector3f& i) {
                s.desc.lights.push_back({p, i});
            },
            py::arg("position"), py::arg("intensity") = Eigen::Vector3f::Ones().eval())
        .def_property_readonly("objects", [](const PythonScene& s) { return s.desc.objects; })
        .def_property_readonly(
            "clouds", [](const PythonScene& s) { return s.clouds; },
            "Each object's bde.Cloud, or None where its path is read.")
        .def("add_object", &addObject,
             "Adds an object: a bde.Cloud held in memory, or a path read when rendering. "
             "material None: the scene's. point_colors: the cloud's colours are the diffuse "
             "albedo even though a material is given (otherwise they are only without one).",
             py::arg("cloud"), py::arg("transform") = Transform{}, py::arg("material") = py::none(),
             py::arg("point_colors") = false)
        .def_property_readonly("warnings", [](const PythonScene& s) { return s.desc.warnings; });
}

// What render() returns: the image, the camera it was seen from and what it took.
struct Rendering {
    py::object image;
    py::dict passes;
    CameraDesc camera;
    render::RenderStats stats;
    render::BuildReport build;
};

// The passes asked for, as arrays: albedo and normal (h, w, 3), depth (h, w), samples
// (h, w) uint32.
py::dict passesToPython(ImagePasses&& p, const std::vector<std::string>& names) {
    const py::ssize_t h = p.albedo.height, w = p.albedo.width;
    py::dict out;
    for (const std::string& name : names) {
        if (name == "albedo") out["albedo"] = adopt(std::move(p.albedo.rgb), {h, w, 3});
        if (name == "normal") out["normal"] = adopt(std::move(p.normal.rgb), {h, w, 3});
        if (name == "depth") out["depth"] = adopt(std::move(p.depth), {h, w});
        if (name == "samples") out["samples"] = adopt(std::move(p.samples), {h, w});
        if (name == "variance") out["variance"] = adopt(std::move(p.variance), {h, w});
        if (name == "emission" && !p.emission.rgb.empty())
            out["emission"] = adopt(std::move(p.emission.rgb), {h, w, 3});
        if (name == "noisy" && !p.noisy.rgb.empty())
            out["noisy"] = adopt(std::move(p.noisy.rgb), {h, w, 3});
    }
    return out;
}

// A pass from Python for writeExr: (h, w, 3) into an Image, checked against the image.
Image passImage(const py::handle& value, int width, int height, const char* name) {
    const auto a = py::cast<InArray<float>>(value);
    if (a.ndim() != 3 || a.shape(0) != height || a.shape(1) != width || a.shape(2) != 3)
        throw py::value_error(std::string("passes['") + name + "']: expected shape (" +
                              std::to_string(height) + ", " + std::to_string(width) + ", 3), got " +
                              shapeText(a));
    Image image(width, height);
    image.rgb.assign(a.data(), a.data() + a.size());
    return image;
}

template <class T>
std::vector<T> passPlane(const py::handle& value, int width, int height, const char* name) {
    const auto a = py::cast<InArray<T>>(value);
    if (a.ndim() != 2 || a.shape(0) != height || a.shape(1) != width)
        throw py::value_error(std::string("passes['") + name + "']: expected shape (" +
                              std::to_string(height) + ", " + std::to_string(width) + "), got " +
                              shapeText(a));
    return std::vector<T>(a.data(), a.data() + a.size());
}

ImagePasses passesFromPython(const py::dict& passes, int width, int height) {
    ImagePasses p;
    for (const auto& [key, value] : passes) {
        const std::string name = py::cast<std::string>(key);
        if (name == "albedo")
            p.albedo = passImage(value, width, height, "albedo");
        else if (name == "normal")
            p.normal = passImage(value, width, height, "normal");
        else if (name == "depth")
            p.depth = passPlane<float>(value, width, height, "depth");
        else if (name == "samples")
            p.samples = passPlane<std::uint32_t>(value, width, height, "samples");
        else if (name == "variance")
            p.variance = passPlane<float>(value, width, height, "variance");
        else if (name == "emission")
            p.emission = passImage(value, width, height, "emission");
        else if (name == "noisy")
            p.noisy = passImage(value, width, height, "noisy");
        else
            throw py::value_error("passes: '" + name +
                                  "': expected albedo, normal, depth, samples, variance, "
                                  "emission or noisy");
    }
    return p;
}

// The scene's clouds as bde-render reads them, its in-memory ones taken as they are.
std::vector<PointCloud> sceneClouds(const PythonScene& s) {
    std::vector<std::optional<PointCloud>> given(s.desc.objects.size());
    for (std::size_t i = 0; i < given.size(); ++i)
        if (!s.clouds[i].is_none()) given[i] = cloudFromPython(s.clouds[i]);
    py::gil_scoped_release release;
    return io::readSceneClouds(s.desc, std::move(given));
}

Rendering renderScene(const PythonScene& s, py::object callback) {
    if (s.desc.objects.empty()) throw UsageError("the scene has no objects: add_object first");
    SceneDesc desc = s.desc;
    const std::vector<PointCloud> clouds = sceneClouds(s);
    PythonProgress progress(std::move(callback));
    const render::BuildProgress building{progress.phase("normals"), progress.phase("radii"),
                                         progress.phase("tree")};
    Rendering r;
    Image image;
    ImagePasses passes;
    const bool wantPasses = !desc.render.passes.empty();
    {
        py::gil_scoped_release release;
        const render::RenderScene built =
            render::buildRenderScene(desc, clouds, r.build, nullptr, building);
        if (desc.camera.automatic) desc.camera = render::automaticCamera(desc, built, clouds);
        image = render::renderImage(built, desc, r.stats, progress.phase("rendering"),
                                    wantPasses ? &passes : nullptr);
    }
    if (wantPasses) r.passes = passesToPython(std::move(passes), desc.render.passes);
    r.camera = desc.camera;
    r.image = adopt(std::move(image.rgb), {py::ssize_t(image.height), py::ssize_t(image.width), 3});
    return r;
}

void bindRendering(py::module_& m) {
    py::class_<render::RenderStats>(m, "RenderStats", "Rays traced and the time they took.")
        .def_readonly("camera_rays", &render::RenderStats::cameraRays)
        .def_readonly("shadow_rays", &render::RenderStats::shadowRays)
        .def_readonly("bounce_rays", &render::RenderStats::bounceRays)
        .def_readonly("seconds", &render::RenderStats::seconds)
        .def_property_readonly("rays", &render::RenderStats::rays);
    py::class_<render::BuildReport>(m, "BuildReport", "What building the surfels took.")
        .def_readonly("surfels", &render::BuildReport::surfels)
        .def_readonly("normals_estimated", &render::BuildReport::normalsEstimated)
        .def_readonly("normals_failed", &render::BuildReport::normalsFailed)
        .def_readonly("radius_source", &render::BuildReport::radiusSource)
        .def_readonly("normal_seconds", &render::BuildReport::normalSeconds)
        .def_readonly("radius_seconds", &render::BuildReport::radiusSeconds)
        .def_readonly("tree_seconds", &render::BuildReport::treeSeconds);
    py::class_<Rendering>(m, "Rendering", "A rendered image and how it was made.")
        .def_readonly("image", &Rendering::image,
                      "(height, width, 3) float32 linear RGB, top row first, exposure applied.")
        .def_readonly("passes", &Rendering::passes,
                      "The passes scene.render.passes asks for, by name: 'albedo', 'normal', "
                      "'emission' and 'noisy' (height, width, 3), 'depth' (height, width; 1e10 "
                      "where nothing was hit), 'variance' (height, width), 'samples' (height, "
                      "width) uint32.")
        .def_readonly("camera", &Rendering::camera, "The camera used (framed, if automatic).")
        .def_readonly("stats", &Rendering::stats)
        .def_readonly("build", &Rendering::build);
    m.def("render", &renderScene,
          "Renders a scene as bde-render does: reads the clouds given by path, builds the "
          "surfels (normals and radii where missing) and their tree, frames the camera if "
          "automatic, traces. The same scene gives the same image, bit for bit, as bde-render. "
          "progress: None, or a callable progress(fraction, phase) for the phases 'normals', "
          "'radii', 'tree' (those that happen) and 'rendering'.",
          py::arg("scene"), py::arg("progress") = py::none());
}

void bindImages(py::module_& m) {
    m.def(
        "write_image",
        [](const InArray<float>& rgb, const std::string& path, const py::dict& passes, bool half) {
            if (rgb.ndim() != 3 || rgb.shape(2) != 3)
                throw py::value_error("image: expected (height, width, 3), got " + shapeText(rgb));
            Image image(int(rgb.shape(1)), int(rgb.shape(0)));
            image.rgb.assign(rgb.data(), rgb.data() + rgb.size());
            const bool exr = path.size() >= 4 && path.compare(path.size() - 4, 4, ".exr") == 0;
            if (!exr && (passes.size() || half))
                throw UsageError(path + ": passes and half floats need an .exr path");
            const ImagePasses p = passesFromPython(passes, image.width, image.height);
            py::gil_scoped_release release;
            if (exr)
                io::writeExr(image, p, path, half);
            else
                io::writeImage(image, path);
        },
        "Writes a linear RGB image as .pfm (float), .png (8-bit sRGB of the clamped values) or "
        ".exr (OpenEXR, float or half, with `passes` as Rendering.passes gives them), "
        "atomically.",
        py::arg("image"), py::arg("path"), py::arg("passes") = py::dict(), py::arg("half") = false);
    m.def(
        "read_image",
        [](const std::string& path) -> py::object {
            const bool png = path.size() >= 4 && path.compare(path.size() - 4, 4, ".png") == 0;
            const bool exr = path.size() >= 4 && path.compare(path.size() - 4, 4, ".exr") == 0;
            if (exr) {
                io::ExrChannels file = io::readExr(path);
                py::dict channels;
                for (auto& [name, values] : file.channels)
                    channels[py::str(name)] = adopt(std::move(values), {file.height, file.width});
                return channels;
            }
            if (png) {
                Image8 image = io::readPng(path);
                return adopt(std::move(image.rgb), {image.height, image.width, 3});
            }
            Image image = io::readPfm(path);
            return adopt(std::move(image.rgb), {image.height, image.width, 3});
        },
        "Reads a PFM as (height, width, 3) float32 linear RGB, a .png as uint8 sRGB, or an "
        ".exr as a dict of its channels by name ('R', 'G', 'B', 'albedo.R', 'Z', ...), each "
        "(height, width) float32.",
        py::arg("path"));
    m.def(
        "denoise",
        [](const InArray<float>& rgb, const py::dict& passes, int iterations, float sigmaLuminance,
           float normalPower, float sigmaDepth) {
            if (rgb.ndim() != 3 || rgb.shape(2) != 3)
                throw py::value_error("image: expected (height, width, 3), got " + shapeText(rgb));
            if (iterations < 0) throw UsageError("iterations: expected 0 or more");
            Image noisy(int(rgb.shape(1)), int(rgb.shape(0)));
            noisy.rgb.assign(rgb.data(), rgb.data() + rgb.size());
            const ImagePasses p = passesFromPython(passes, noisy.width, noisy.height);
            const std::size_t n = std::size_t(noisy.width) * noisy.height;
            if (p.albedo.rgb.empty() || p.normal.rgb.empty() || p.depth.size() != n ||
                p.variance.size() != n)
                throw UsageError("denoise: expected the albedo, normal, depth and variance passes");
            Image out;
            {
                py::gil_scoped_release release;
                out = render::denoise(noisy, p,
                                      {iterations, sigmaLuminance, normalPower, sigmaDepth});
            }
            return adopt(std::move(out.rgb), {py::ssize_t(out.height), py::ssize_t(out.width), 3});
        },
        "The denoiser of denoise=\"true\" applied to a rendered image: `passes` as "
        "Rendering.passes gives them, with 'albedo', 'normal', 'depth' and 'variance' (and "
        "'emission', the light seen directly, left unfiltered; none if absent). The filter's "
        "parameters as in bde/render/denoise.h.",
        py::arg("image"), py::arg("passes"),
        py::arg("iterations") = render::DenoiseOptions{}.iterations,
        py::arg("sigma_luminance") = render::DenoiseOptions{}.sigmaLuminance,
        py::arg("normal_power") = render::DenoiseOptions{}.normalPower,
        py::arg("sigma_depth") = render::DenoiseOptions{}.sigmaDepth);
}

}  // namespace

void bindScene(py::module_& m) {
    bindTransformAndMaterial(m);
    bindCamera(m);
    bindSettings(m);
    bindSceneClass(m);
    bindRendering(m);
    bindImages(m);
}

}  // namespace bde::python
