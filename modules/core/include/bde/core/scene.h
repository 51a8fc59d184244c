// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The scene as plain data (pbrt's "describe" step): camera, render settings, the clouds to
// load with their transforms and materials, and the lights. io reads it from the scene
// XML (docs/scene-xml.md); render turns it, with the loaded clouds, into an image.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bde/core/image.h"
#include "bde/core/object.h"
#include "bde/core/surfel_shape.h"

namespace bde {

/// The thesis's camera: position, the point looked at, up; clipping distances along the
/// view direction; full fields of view in degrees (one may be derived from the aspect).
struct CameraDesc {
    enum class Model { Perspective, Orthographic };
    Eigen::Vector3f position = {0, 0, 1};
    Eigen::Vector3f lookAt = Eigen::Vector3f::Zero();
    Eigen::Vector3f up = Eigen::Vector3f::UnitY();
    float hither = 0.01f, yon = 1000.0f;
    std::optional<float> angleX, angleY;  ///< degrees; neither given: angle_y 40
    Model model = Model::Perspective;
    float orthoWidth = 2.0f;  ///< orthographic: world units across the image
    /// Lens shift (Blender's shift_x, shift_y): the image moves across the image plane by
    /// these fractions of its larger side, x right and y up, while the view direction
    /// stays; an off-centre principal point, as a depth camera's.
    Eigen::Vector2f shift = Eigen::Vector2f::Zero();
    /// Frame the scene's surfels (render::frameCamera) instead of position / lookAt / up:
    /// no <camera> element, or auto="true" on it.
    bool automatic = false;
};

/// One key of a camera path: the camera at `frame` (<camera frame="F" ...>).
struct CameraKey {
    int frame = 0;
    CameraDesc camera;
};

/// The camera at `frame` of a path of keys in increasing frame order: a key's camera at
/// its frame; between two keys, position, point looked at, up, clipping distances, fields
/// of view and orthographic width interpolated linearly, the model the earlier key's.
/// UsageError for a frame outside the keys' range or where the interpolated up vector
/// is parallel to the view.
CameraDesc cameraAtFrame(const std::vector<CameraKey>& path, int frame);

/// How to render (the <render> element).
struct RenderSettings {
    enum class Illumination { Unlit, Hard, MonteCarlo };
    enum class Sampler { Random, Deterministic, Qmc };
    /// How rays are traced: through the thesis's SAH k-d tree, through the 4-wide BVH
    /// (every surfel in one leaf; faster to build, and faster on closed scenes of
    /// overlapping discs: docs/performance.md), or by testing every surfel (None: the
    /// XML's kd_accel="false", the reference the trees are checked against).
    enum class Accelerator { KdTree, Bvh, None };
    int width = 640, height = 480;
    SurfelShape surfel = SurfelShape::Disc;
    std::optional<float> surfelRadius;  ///< unset: auto (from the neighbour spacing)
    bool antialias = false;             ///< AA: 4 sub-pixel rays per pixel
    bool normalEstimation = false;      ///< estimate normals even when the cloud has them
    bool estimationAccelerated = true;  ///< k-d tree (true) or brute force for the neighbours
    float weightExponent = 0.0f;        ///< r_func
    float maxDistance = 0.0f;           ///< max_dist: neighbour radius (0: 16 nearest)
    float minDistance = 0.0f;           ///< min_dist
    Accelerator accelerator = Accelerator::Bvh;
    int kdNodes = 10;  ///< the k-d tree's leaf size: at most this many surfels make a leaf
    Illumination illumination = Illumination::Hard;
    int samples = 16;  ///< paths per pixel (montecarlo)
    Sampler sampler = Sampler::Qmc;
    int maxDepth = 4;  ///< bounces after the first hit
    std::uint64_t seed = 1;
    Eigen::Vector3f ambient = Eigen::Vector3f::Zero();  ///< environment radiance
    float exposure = 1.0f;
    int threads = 0;              ///< build and render budget; 0: the caller's (threads.h)
    bool roulette = false;        ///< Russian roulette after 3 bounces (unbiased)
    bool sampleEmitters = false;  ///< next-event estimation to emissive disc surfels too
    /// Bounces drawn from the whole BRDF (Phong lobe too), and with sampleEmitters both
    /// strategies weighted by multiple importance sampling; false: cosine bounces only.
    bool importance = true;
    /// Adaptive sampling (montecarlo): a pixel stops after minSamples once the relative
    /// standard error of its mean luminance is below noiseThreshold; `samples` is the most.
    bool adaptive = false;
    /// Denoise the Monte Carlo estimate (render::denoise, guided by the first-hit passes);
    /// the noisy estimate stays available as a pass.
    bool denoise = false;
    float noiseThreshold = 0.01f;
    int minSamples = 16;
    /// Passes written beside the image into an .exr output, among "albedo", "normal",
    /// "depth" and "samples" (see ImagePasses in bde/core/image.h).
    std::vector<std::string> passes = {};
    bool exrHalf = false;  ///< .exr colour, albedo and normal as 16-bit half floats
    bool blend = false;    ///< blend overlapping discs seen by camera rays (thesis 8.5)
    std::string output;    ///< image path (relative to the XML's folder)
    /// Render only these pixels of the width x height image (bde-render --crop / --tile;
    /// not in the XML): the image is the crop's size and every pixel in it is exactly the
    /// whole render's. Not with denoise, which filters across the whole image.
    std::optional<PixelRect> crop;
};

/// A point light: position and radiant intensity per channel (W/sr).
struct PointLight {
    Eigen::Vector3f position = Eigen::Vector3f::Zero();
    Eigen::Vector3f intensity = Eigen::Vector3f::Ones();
};

/// A cloud file to load into the scene, with its transform and (optional) material.
struct SceneObjectDesc {
    std::string path;  ///< resolved against the XML's folder; "-" is stdin
    Transform transform;
    std::optional<Material> material;  ///< unset: the scene's material, or the cloud's own
    bool diffuseGiven =
        false;      ///< the material names a diffuse colour (else point colours may serve)
    long line = 0;  ///< where it was declared, for messages
};

struct SceneDesc {
    std::string file;                   ///< the XML file it came from
    CameraDesc camera;                  ///< with a camera path: its first key's
    std::vector<CameraKey> cameraPath;  ///< several <camera frame="F">; empty: one still camera
    RenderSettings render;
    Material material;  ///< the top-level <material>: for d_path and objects without one
    bool materialDiffuseGiven = false;     ///< the top-level material names a diffuse colour
    std::vector<SceneObjectDesc> objects;  ///< d_path first (if any), then each <object>
    std::vector<PointLight> lights;        ///< <light> elements and l_path's lines
    std::vector<std::string> warnings;     ///< with strict="false": what was ignored
};

}  // namespace bde
