// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/render/render_scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "bde/core/color.h"
#include "bde/core/error.h"
#include "bde/kdtree/point_tree.h"
#include "bde/kdtree/surfel_radius.h"
#include "bde/normals/normal_estimation.h"

namespace bde::render {

namespace {

double secondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

Eigen::AlignedBox3f surfelBounds(const RenderScene& scene) {
    Eigen::AlignedBox3f box;
    for (std::size_t i = 0; i < scene.size(); ++i)
        box.extend(Eigen::Map<const Eigen::Vector3f>(&scene.positions[3 * i]));
    return box;
}

SceneDesc sceneOfCloud(const std::string& path, RenderSettings::Surfel shape,
                       std::optional<float> radius) {
    SceneDesc scene;
    scene.file = path;
    scene.render.surfel = shape;
    scene.render.surfelRadius = radius;
    SceneObjectDesc object;
    object.path = path;
    scene.objects.push_back(object);
    return scene;
}

RenderScene buildRenderScene(const SceneDesc& scene, const std::vector<PointCloud>& clouds,
                             BuildReport& report, SavedTree* saved) {
    if (clouds.size() != scene.objects.size())
        throw InternalError("one cloud per scene object expected");
    const RenderSettings& rs = scene.render;
    const bool discs = rs.surfel == RenderSettings::Surfel::Disc;
    RenderScene out;
    out.lights = scene.lights;
    std::vector<std::string> radiusSources;

    for (std::size_t k = 0; k < clouds.size(); ++k) {
        const PointCloud& cloud = clouds[k];
        const SceneObjectDesc& od = scene.objects[k];
        const std::size_t n = cloud.size();
        // ---- materials: the object's, else the cloud's own objects', else the scene's
        std::vector<std::uint32_t> pointMaterial(n);
        std::vector<bool> useColours;  // per material of this object: diffuse from point colours
        std::vector<Transform> transforms;
        const std::uint32_t firstMaterial = static_cast<std::uint32_t>(out.materials.size());
        if (od.material) {
            out.materials.push_back(*od.material);
            useColours.push_back(!od.diffuseGiven);
            transforms.push_back({});
            std::fill(pointMaterial.begin(), pointMaterial.end(),
                      std::uint32_t(out.materials.size() - 1));
        } else if (!cloud.objects.empty()) {
            for (const CloudObject& o : cloud.objects) {
                out.materials.push_back(o.material);
                useColours.push_back(false);  // a BDE file's material names its diffuse
                transforms.push_back(o.transform);
            }
            for (std::size_t i = 0; i < n; ++i)
                pointMaterial[i] =
                    firstMaterial + (cloud.hasObjectIndex() ? cloud.objectIndex[i] : 0);
        } else {
            out.materials.push_back(scene.material);
            useColours.push_back(!scene.materialDiffuseGiven);
            transforms.push_back({});
            std::fill(pointMaterial.begin(), pointMaterial.end(),
                      std::uint32_t(out.materials.size() - 1));
        }
        // ---- positions (and given normals) into world space: the scene's transform after
        // the cloud's own object transform
        const Eigen::Affine3f sceneM = od.transform.matrix();
        std::vector<float> pos(3 * n), nrm;
        const bool haveNormals = cloud.hasNormals() && !rs.normalEstimation;
        if (haveNormals) nrm.resize(3 * n);
        for (std::size_t i = 0; i < n; ++i) {
            const Eigen::Affine3f m =
                sceneM * transforms[pointMaterial[i] - firstMaterial].matrix();
            Eigen::Map<Eigen::Vector3f> pw(&pos[3 * i]);
            // A georeferenced cloud's origin joins in double, then world space is float.
            pw = (m.cast<double>() * (cloud.origin + cloud.position(i).cast<double>()))
                     .cast<float>();
            if (haveNormals) {
                // Normals transform by the inverse transpose (non-uniform scale).
                const Eigen::Vector3f nw = m.linear().inverse().transpose() *
                                           Eigen::Map<const Eigen::Vector3f>(&cloud.normals[3 * i]);
                Eigen::Map<Eigen::Vector3f> nwMap(&nrm[3 * i]);
                nwMap = nw.normalized();
            }
        }
        // ---- normals where missing (discs need them to be discs at all)
        if (discs && !haveNormals) {
            auto t0 = std::chrono::steady_clock::now();
            normals::NormalOptions no;
            no.k = rs.maxDistance > 0 ? 0 : 16;
            no.radius = rs.maxDistance;
            no.minDistance = rs.minDistance;
            no.weightExponent = rs.weightExponent;
            no.backend = rs.estimationAccelerated ? normals::SearchBackend::KdTree
                                                  : normals::SearchBackend::BruteForce;
            no.threads = rs.threads;
            normals::NormalResult r = normals::estimateNormals(pos.data(), n, no);
            nrm = std::move(r.normals);
            report.normalsEstimated += n - r.failed;
            report.normalsFailed += r.failed;
            report.normalSeconds += secondsSince(t0);
        }
        // ---- radii: the cloud's field (scaled), a given radius, or from the spacing
        std::vector<float> rad;
        auto t0 = std::chrono::steady_clock::now();
        if (cloud.hasRadii()) {
            const float s = od.transform.scale.cwiseAbs().maxCoeff();
            rad.resize(n);
            for (std::size_t i = 0; i < n; ++i) rad[i] = cloud.radii[i] * s;
            radiusSources.push_back("cloud");
        } else if (rs.surfelRadius) {
            rad.assign(n, *rs.surfelRadius);
            radiusSources.push_back("given");
        } else if (!cloud.hasObjectIndex() || cloud.objects.size() <= 1) {
            rad = kdtree::estimateSurfelRadii(pos.data(), n);
            radiusSources.push_back("auto");
        } else {
            // From the spacing within each of the cloud's objects: a nearby parallel
            // surface of another object (a lamp under a ceiling) must not shrink them.
            rad.assign(n, 0.0f);
            for (std::uint32_t obj = 0; obj < cloud.objects.size(); ++obj) {
                std::vector<float> part;
                std::vector<std::size_t> members;
                for (std::size_t i = 0; i < n; ++i)
                    if (cloud.objectIndex[i] == obj) {
                        part.insert(part.end(), &pos[3 * i], &pos[3 * i] + 3);
                        members.push_back(i);
                    }
                const std::vector<float> r =
                    kdtree::estimateSurfelRadii(part.data(), members.size());
                for (std::size_t j = 0; j < members.size(); ++j) rad[members[j]] = r[j];
            }
            radiusSources.push_back("auto per object");
        }
        report.radiusSeconds += secondsSince(t0);
        // ---- albedo
        std::vector<float> alb(3 * n);
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t mi = pointMaterial[i];
            for (int a = 0; a < 3; ++a)
                alb[3 * i + a] = (useColours[mi - firstMaterial] && cloud.hasColors())
                                     ? srgbToLinear(float(cloud.colors[3 * i + a]) / 255.0f)
                                     : out.materials[mi].diffuse[a];
        }
        // ---- append, leaving out surfels without a normal (a disc needs one)
        for (std::size_t i = 0; i < n; ++i) {
            if (discs && !std::isfinite(nrm[3 * i])) continue;
            out.positions.insert(out.positions.end(), &pos[3 * i], &pos[3 * i] + 3);
            if (discs) out.normals.insert(out.normals.end(), &nrm[3 * i], &nrm[3 * i] + 3);
            out.radii.push_back(rad[i]);
            out.albedo.insert(out.albedo.end(), &alb[3 * i], &alb[3 * i] + 3);
            out.material.push_back(pointMaterial[i]);
        }
    }
    for (std::size_t s = 0; s < radiusSources.size(); ++s)
        report.radiusSource += (s ? "," : "") + radiusSources[s];
    out.view = {
        out.positions.data(), discs ? out.normals.data() : nullptr,
        out.radii.data(),     0.0f,
        out.radii.size(),     discs ? kdtree::SurfelShape::Disc : kdtree::SurfelShape::Sphere};
    report.surfels = out.size();

    // ---- emitters, chosen in proportion to their discs' power; the renderer divides
    // each draw by the number of discs covering the drawn point (emitterCover).
    if (discs && rs.sampleEmitters) {
        std::vector<float> emitterPositions;
        double total = 0;
        for (std::size_t i = 0; i < out.size(); ++i) {
            const float emission = out.materials[out.material[i]].emission.mean();
            if (!(out.materials[out.material[i]].emission.maxCoeff() > 0)) continue;
            out.emitters.push_back(static_cast<std::uint32_t>(i));
            emitterPositions.insert(emitterPositions.end(), &out.positions[3 * i],
                                    &out.positions[3 * i] + 3);
            total += M_PI * double(out.radii[i]) * out.radii[i] * emission;
            out.emitterCdf.push_back(float(total));
        }
        for (float& c : out.emitterCdf) c = float(c / total);
        out.emitterTree = kdtree::buildPointTree(emitterPositions.data(), out.emitters.size());
    }

    // ---- the tree
    out.useTree = rs.kdAccel;
    auto t1 = std::chrono::steady_clock::now();
    if (saved) {
        kdtree::checkTreeMatches(saved->info, out.view, saved->name);
        out.tree = std::move(saved->tree);
        kdtree::attachSurfels(out.tree, out.view);
        out.useTree = true;
        report.treeLoaded = true;
    } else if (out.useTree) {
        kdtree::SahOptions so;
        so.maxLeaf = static_cast<std::uint32_t>(rs.kdNodes);
        out.tree = kdtree::buildSurfelTree(out.view, so);
    }
    report.treeSeconds = secondsSince(t1);
    return out;
}

}  // namespace bde::render
