// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bench_scenes.h"

#include <cmath>
#include <filesystem>
#include <random>

#include "bde/io/cloud_io.h"
#include "bde/io/file_util.h"
#include "bde/io/scene_xml.h"
#include "bde/normals/normal_estimation.h"
#include "bde/normals/orientation.h"

namespace bde::bench {

SceneDesc demoRoom(const std::string& scenes, const std::string& data,
                   std::vector<PointCloud>& clouds) {
    const std::string xmlPath = scenes + "/cornell_mc.xml";
    std::string xml(io::readFileOrStdin(xmlPath).view());
    const std::string bunnyPath =
        (std::filesystem::temp_directory_path() / "bde-bench-bunny-normals.ply").string();
    PointCloud bunny = io::readCloud(data + "/bun_zipper.ply");
    normals::NormalOptions no;
    normals::NormalResult n = normals::estimateNormals(bunny.positions.data(), bunny.size(), no);
    normals::orientByMinimumSpanningTree(bunny.positions.data(), bunny.size(), n.normals.data());
    bunny.normals = std::move(n.normals);
    io::writeCloud(bunny, bunnyPath);
    const std::string demoPath = "../out/bunny_normals.ply";
    xml.replace(xml.find(demoPath), demoPath.size(), bunnyPath);
    SceneDesc scene = io::readSceneFromMemory(xml, xmlPath);
    for (const SceneObjectDesc& object : scene.objects)
        clouds.push_back(io::readCloud(object.path));
    std::filesystem::remove(bunnyPath);
    return scene;
}

namespace {

// Monte Carlo settings every closed scene shares (the image size is the caller's).
void closedSettings(SceneDesc& scene) {
    scene.render.illumination = RenderSettings::Illumination::MonteCarlo;
    scene.render.maxDepth = 4;
    scene.render.samples = 4;
    scene.camera.angleY = 60;
}

// Appends `cloud` to the scene's clouds as an object of the given material.
void addObject(SceneDesc& scene, std::vector<PointCloud>& clouds, PointCloud cloud,
               const Eigen::Vector3f& diffuse, const Eigen::Vector3f& emission) {
    cloud.width = static_cast<std::uint32_t>(cloud.size());
    clouds.push_back(std::move(cloud));
    SceneObjectDesc object;
    Material m;
    m.diffuse = diffuse;
    m.emission = emission;
    object.material = m;
    object.diffuseGiven = true;
    scene.objects.push_back(object);
}

void addSurfel(PointCloud& c, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
    c.positions.insert(c.positions.end(), {p.x(), p.y(), p.z()});
    c.normals.insert(c.normals.end(), {n.x(), n.y(), n.z()});
}

}  // namespace

SceneDesc closedSphere(std::size_t n, std::vector<PointCloud>& clouds) {
    PointCloud shell;
    const double golden = M_PI * (3 - std::sqrt(5.0));
    for (std::size_t i = 0; i < n; ++i) {  // a Fibonacci sphere: nearly even spacing
        const double y = 1 - 2 * (double(i) + 0.5) / double(n), r = std::sqrt(1 - y * y);
        const Eigen::Vector3f p(float(r * std::cos(golden * double(i))), float(y),
                                float(r * std::sin(golden * double(i))));
        addSurfel(shell, p, -p);
    }
    SceneDesc scene;
    closedSettings(scene);
    scene.camera.position = {0, 0, 0.2f};
    scene.camera.lookAt = {1, 0, 0};
    scene.render.surfelRadius = 2 * std::sqrt(4 * float(M_PI) / float(n));
    scene.lights.push_back({{-0.3f, 0.2f, 0}, Eigen::Vector3f::Constant(0.5f)});
    addObject(scene, clouds, std::move(shell), Eigen::Vector3f::Constant(0.5f),
              Eigen::Vector3f::Constant(0.5f));
    return scene;
}

SceneDesc closedRoom(std::size_t n, std::vector<PointCloud>& clouds) {
    const Eigen::Vector3f size(3, 2.5f, 4);
    const float area = 2 * (size.x() * size.y() + size.y() * size.z() + size.z() * size.x());
    const float spacing = std::sqrt(area / float(n));
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> jitter(-0.3f, 0.3f);
    // Walls, then the lamp: each a cloud of its own, for its material.
    PointCloud walls[3], lamp;  // 0: white, 1: left (red), 2: right (green)
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            Eigen::Vector3f normal = Eigen::Vector3f::Zero();
            normal[axis] = side ? -1.0f : 1.0f;
            for (float a = spacing / 2; a < size[u]; a += spacing)
                for (float b = spacing / 2; b < size[v]; b += spacing) {
                    Eigen::Vector3f p;
                    p[axis] = side ? size[axis] : 0.0f;
                    p[u] = a + spacing * jitter(rng);
                    p[v] = b + spacing * jitter(rng);
                    const bool ceilingLamp = axis == 1 && side == 1 &&
                                             std::abs(p.x() - 1.5f) < 0.4f &&
                                             std::abs(p.z() - 2.0f) < 0.4f;
                    PointCloud& into = ceilingLamp ? lamp : axis == 0 ? walls[1 + side] : walls[0];
                    addSurfel(into, p, normal);
                }
        }
    const Eigen::Vector3f colours[3] = {
        {0.75f, 0.75f, 0.75f}, {0.7f, 0.15f, 0.1f}, {0.15f, 0.6f, 0.15f}};
    SceneDesc scene;
    closedSettings(scene);
    scene.render.sampleEmitters = true;
    scene.render.surfelRadius = 1.5f * spacing;
    scene.camera.position = {1.5f, 1.25f, 3.8f};
    scene.camera.lookAt = {1.5f, 1.0f, 0};
    for (int w = 0; w < 3; ++w)
        addObject(scene, clouds, std::move(walls[w]), colours[w], Eigen::Vector3f::Zero());
    addObject(scene, clouds, std::move(lamp), Eigen::Vector3f::Constant(0.8f),
              Eigen::Vector3f::Constant(12));
    return scene;
}

}  // namespace bde::bench
