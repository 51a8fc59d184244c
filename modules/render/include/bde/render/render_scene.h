// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The scene built for rendering (pbrt's "build" step): every cloud transformed into world
// space and merged into one set of surfels, with normals (estimated where missing),
// radii, per-point linear albedo and material, the lights, and the k-d tree.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bde/core/point_cloud.h"
#include "bde/core/progress.h"
#include "bde/core/scene.h"
#include "bde/kdtree/point_tree.h"
#include "bde/kdtree/surfel_bvh.h"
#include "bde/kdtree/surfel_tree.h"
#include "bde/kdtree/tree_file.h"

namespace bde::render {

struct BuildReport;
struct SavedTree;
struct BuildProgress;

/// The surfels' arrays, world space, as buildRenderScene fills them for a RenderScene.
struct SurfelArrays {
    std::vector<float> positions, normals, radii;  ///< 3N, 3N (discs; empty for spheres), N
    std::vector<float> albedo;                     ///< 3N linear diffuse albedo
    std::vector<std::uint32_t> material;           ///< N, index into materials
    std::vector<Material> materials;
    std::vector<PointLight> lights;
    /// Emissive disc surfels for next-event estimation (sample_emitters): their indices,
    /// the cumulative distribution of their power (pi r^2 x mean emission), and for each
    /// emitter e the emitters whose discs can overlap its own (centres no farther apart
    /// than the two radii; e among them), as a list at
    /// emitterOverlaps[emitterOverlapStart[e] .. emitterOverlapStart[e + 1]): overlapping
    /// discs cover the emitting surface several times, and a point drawn on one of them
    /// counts 1 / (discs covering it), found among that disc's overlaps.
    std::vector<std::uint32_t> emitters;
    std::vector<float> emitterCdf;
    std::vector<std::uint32_t> emitterOverlapStart, emitterOverlaps;
};

/// The scene built for rendering: its surfels' arrays, the view of them that the trees
/// index, and the accelerator rays are traced through. Read-only once built, so that the
/// view and the trees always describe the arrays (buildRenderScene makes one).
class RenderScene {
  public:
    using Accelerator = RenderSettings::Accelerator;

    RenderScene() = default;
    RenderScene(RenderScene&&) = default;  // the view points into the arrays: move only
    RenderScene& operator=(RenderScene&&) = default;
    RenderScene(const RenderScene&) = delete;
    RenderScene& operator=(const RenderScene&) = delete;

    std::size_t size() const { return arrays_.radii.size(); }
    const SurfelArrays& arrays() const { return arrays_; }
    const std::vector<float>& positions() const { return arrays_.positions; }
    const std::vector<float>& normals() const { return arrays_.normals; }
    const std::vector<float>& radii() const { return arrays_.radii; }
    const std::vector<float>& albedo() const { return arrays_.albedo; }
    const std::vector<std::uint32_t>& material() const { return arrays_.material; }
    const std::vector<Material>& materials() const { return arrays_.materials; }
    const std::vector<PointLight>& lights() const { return arrays_.lights; }
    const std::vector<std::uint32_t>& emitters() const { return arrays_.emitters; }
    const std::vector<float>& emitterCdf() const { return arrays_.emitterCdf; }
    const std::vector<std::uint32_t>& emitterOverlapStart() const {
        return arrays_.emitterOverlapStart;
    }
    const std::vector<std::uint32_t>& emitterOverlaps() const { return arrays_.emitterOverlaps; }
    const SurfelView& view() const { return view_; }  ///< over the arrays

    /// How rays are traced: through tree(), through bvh(), or by testing every surfel
    /// (None). A saved tree is a k-d tree.
    Accelerator accelerator() const { return accelerator_; }
    const kdtree::SurfelTree& tree() const { return tree_; }
    const kdtree::SurfelBvh& bvh() const { return bvh_; }

    /// Traces through `accelerator` from now on, building it over the surfels first if it
    /// is not built (the k-d tree with leaves of at most `maxLeaf` surfels): for comparing
    /// the accelerators on one scene.
    void useAccelerator(Accelerator accelerator, std::uint32_t maxLeaf = 10,
                        const Progress& progress = {});

  private:
    friend RenderScene buildRenderScene(const SceneDesc&, const std::vector<PointCloud>&,
                                        BuildReport&, SavedTree*, const BuildProgress&);
    SurfelArrays arrays_;
    SurfelView view_;
    Accelerator accelerator_ = Accelerator::None;
    kdtree::SurfelTree tree_;
    kdtree::SurfelBvh bvh_;
};

/// What building took, for bde-render's summary.
struct BuildReport {
    std::size_t surfels = 0, normalsEstimated = 0;
    std::size_t normalsFailed = 0;  ///< discs left out: too few neighbours for a normal
    std::string radiusSource;       ///< "cloud", "given", "auto" (per object, joined)
    double normalSeconds = 0, radiusSeconds = 0, treeSeconds = 0;
    bool treeLoaded = false;
};

/// A saved tree to use instead of building one (from bde-kdbuild).
struct SavedTree {
    kdtree::SurfelTree tree;
    kdtree::TreeFileInfo info;
    std::string name;  ///< file, for messages
};

/// The bounding box of the built surfels' centres (world space).
Eigen::AlignedBox3f surfelBounds(const RenderScene& scene);

/// The camera of a scene without <camera> (or with auto="true"): render::frameCamera over
/// the built surfels, from the first cloud's sensor when that cloud is placed as it was
/// scanned (its object untransformed). `clouds` are the scene's, as given to
/// buildRenderScene. bde-render and the Python module frame with this one rule.
CameraDesc automaticCamera(const SceneDesc& scene, const RenderScene& built,
                           const std::vector<PointCloud>& clouds);

/// The scene bde-render makes of one cloud file (or "-") rendered as it is: one object,
/// untransformed, with every default of docs/scene-xml.md but the surfel shape and
/// radius (unset: auto). bde-kdbuild builds a cloud's tree over this scene's surfels
/// (buildRenderScene, the one place surfels are made), so the tree fits every scene that
/// renders the same cloud untransformed with that shape, radius and normal settings.
SceneDesc sceneOfCloud(const std::string& path, SurfelShape shape, std::optional<float> radius);

/// How far each long phase of building is (bde/core/progress.h); a phase that does not
/// happen (normals from the files, radii given) is never reported.
struct BuildProgress {
    Progress normals;  ///< estimating the normals of clouds without them (discs)
    Progress radii;    ///< radii from the spacing (surfel_radius auto)
    Progress tree;     ///< building the k-d tree or the BVH (no saved tree)
};

/// Builds the render scene from the description and one loaded cloud per
/// scene.objects entry (same order). Points with invalid coordinates must be gone
/// already. A saved tree must match the built surfels (InputError otherwise).
RenderScene buildRenderScene(const SceneDesc& scene, const std::vector<PointCloud>& clouds,
                             BuildReport& report, SavedTree* saved = nullptr,
                             const BuildProgress& progress = {});

}  // namespace bde::render
