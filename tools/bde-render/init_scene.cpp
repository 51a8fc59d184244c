// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "init_scene.h"

#include <cmath>
#include <cstdio>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"
#include "bde/render/camera.h"

#include "camera_text.h"

namespace bde::tool {

namespace {

constexpr std::uint32_t kMaxSize = 4096;  // the largest sensor image --init renders whole

std::string triple(const Eigen::Vector3f& v) {
    char text[128];
    std::snprintf(text, sizeof text, "%.6g %.6g %.6g", v.x(), v.y(), v.z());
    return text;
}

std::string attributeTriple(const char* prefix, const Eigen::Vector3f& v) {
    char text[160];
    std::snprintf(text, sizeof text, "%s_x=\"%.6g\" %s_y=\"%.6g\" %s_z=\"%.6g\"", prefix, v.x(),
                  prefix, v.y(), prefix, v.z());
    return text;
}

// Quotes a path for an XML attribute.
std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"')
            out += "&quot;";
        else if (c == '&')
            out += "&amp;";
        else if (c == '<')
            out += "&lt;";
        else
            out += c;
    }
    return out + "\"";
}

}  // namespace

std::string initialScene(const std::vector<std::string>& clouds, const std::string& image) {
    // The clouds' bounds in cloud coordinates (a georeferenced origin included), and the
    // first one's sensor.
    Eigen::AlignedBox3f box;
    PointCloud sensor;  // the first cloud's viewpoint and pinhole, no points
    for (std::size_t k = 0; k < clouds.size(); ++k) {
        const PointCloud cloud = io::readCloud(clouds[k]);
        if (cloud.empty()) throw InputError(inFile(clouds[k]), "no points to frame");
        const Eigen::AlignedBox3f b = cloud.bounds();
        box.extend((cloud.origin + b.min().cast<double>()).cast<float>());
        box.extend((cloud.origin + b.max().cast<double>()).cast<float>());
        if (k == 0) sensor = selectPoints(cloud, {});
    }
    // A depth camera's image at its own size (where the scene contract allows it).
    const bool sensorSize =
        sensor.pinhole && sensor.pinhole->width <= kMaxSize && sensor.pinhole->height <= kMaxSize;
    const int width = sensorSize ? int(sensor.pinhole->width) : 640;
    const int height = sensorSize ? int(sensor.pinhole->height) : 480;
    const CameraDesc c = render::frameCamera(CameraDesc{}, box, width, height, &sensor);
    // The light: above and to the right of the camera, bright enough that a surface of
    // albedo 0.8 facing it at the centre shows radiance 0.6 (I = 0.6 pi d^2 / 0.8).
    const Eigen::Vector3f forward = (c.lookAt - c.position).normalized();
    const Eigen::Vector3f right = forward.cross(c.up).normalized();
    const float distance = (c.lookAt - c.position).norm();
    const Eigen::Vector3f light = c.position + 0.6f * distance * c.up + 0.4f * distance * right;
    const float d = (light - c.lookAt).norm();
    const float intensity = 0.6f * float(M_PI) * d * d / 0.8f;

    std::string xml =
        "<?xml version=\"1.0\"?>\n<!-- Written by bde-render --init: a first "
        "picture of\n";
    for (const auto& path : clouds) xml += "       " + path + "\n";
    xml +=
        "     Every value below is BDE's default unless said otherwise; docs/scene-xml.md "
        "says what each means. -->\n<scene>\n";
    xml += std::string(sensor.pinhole ? "  <!-- Seen from the first cloud's depth camera, its lens "
                                        "fitted to its grid"
                       : sensor.viewpoint.isDefault()
                           ? "  <!-- Framed on the clouds' bounds"
                           : "  <!-- Framed on the clouds' bounds, from the first cloud's sensor") +
           " (what bde-render does without <camera>). -->\n";
    char numbers[256];
    std::snprintf(numbers, sizeof numbers, "hither=\"%.6g\" yon=\"%.6g\" %s", c.hither, c.yon,
                  lensAttributes(c).c_str());
    xml += "  <camera " + attributeTriple("p", c.position) + "\n          " +
           attributeTriple("d", c.lookAt) + "\n          " + attributeTriple("up", c.up) +
           "\n          " + numbers + " model=\"perspective\"/>\n";
    xml +=
        "  <!-- hard: one ray per pixel lit by the point lights (fast); montecarlo: global\n"
        "       illumination (set samples=\"64\" or more). ambient=\"0.1 0.1 0.1\" (not the\n"
        "       default 0) keeps the shadows from being pitch black. -->\n";
    xml += "  <render width=\"" + std::to_string(width) + "\" height=\"" + std::to_string(height) +
           "\" output=" + quoted(image) + "\n" +
           "          illumination=\"hard\" samples=\"16\" sampler=\"qmc\" max_depth=\"4\" "
           "seed=\"1\" AA=\"false\"\n"
           "          surfel=\"disc\" surfel_radius=\"auto\" blend=\"false\" "
           "sample_emitters=\"false\" roulette=\"false\"\n"
           "          normal_est=\"false\" est_accel=\"true\" r_func=\"0\" max_dist=\"0\" "
           "min_dist=\"0\"\n"
           "          kd_accel=\"true\" accelerator=\"bvh\" kd_nodes=\"10\" ambient=\"0.1 0.1 "
           "0.1\" exposure=\"1\" "
           "threads=\"0\"/>\n";
    xml +=
        "  <!-- Each cloud with its own colours as albedo, or diffuse 0.8 without; add a\n"
        "       <material diffuse=\"r g b\"/> inside an <object> to change it. -->\n";
    for (const auto& path : clouds) xml += "  <object path=" + quoted(path) + "/>\n";
    xml += "  <!-- Radiant intensity in W/sr: about radiance 0.6 on what faces it. -->\n";
    xml += "  <light position=\"" + triple(light) + "\" intensity=\"" +
           triple(Eigen::Vector3f::Constant(intensity)) + "\"/>\n</scene>\n";
    return xml;
}

}  // namespace bde::tool
