// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The quick look of bde-view: one or more clouds drawn through VTK (positions and colours
// wrapped, not copied), coloured by a mode with a legend, with optional normal glyphs;
// rendered offscreen to an image or shown in an interactive window. VTK stays inside this
// module's .cpp files; nothing here includes it.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bde/core/image.h"
#include "bde/core/point_cloud.h"
#include "bde/view/coloring.h"

namespace bde::view {

/// A camera in cloud coordinates (the first cloud's, origin included).
struct ViewCamera {
    Eigen::Vector3d position = {0, 0, 1}, focalPoint = {0, 0, 0}, up = {0, 1, 0};
    double angleY = 30;                 ///< full vertical field of view, degrees (perspective)
    std::optional<double> orthoHeight;  ///< set: orthographic, world units across the height
};

/// A cloud to show. The cloud must outlive every call it is passed to.
struct ViewCloud {
    const PointCloud* cloud = nullptr;
    std::string name;                 ///< for the title and messages
    std::vector<float> errorDegrees;  ///< N, for ColorMode::Error (empty: no reference)
};

struct ViewOptions {
    ColorBy colorBy;
    std::optional<std::pair<double, double>> range;  ///< legend range; unset: scalarRange
    float pointSize = 2;                             ///< pixels
    bool normals = false;                            ///< draw normal glyphs
    float normalScale = 0;             ///< glyph length, cloud units; 0: 2 x the median spacing
    std::size_t normalEvery = 0;       ///< one glyph per this many points; 0: at most 200,000
    std::optional<ViewCamera> camera;  ///< unset: framed on the bounds, looking down -z
    int width = 1280, height = 720;
    Eigen::Vector3f background = {0.1f, 0.1f, 0.12f};  ///< linear 0..1 as VTK takes it
    bool legend = true;                                ///< scalar bar in scalar modes
    /// Hand every point to VTK, even in large scenes that otherwise draw only the visible
    /// ones (visibility.h): the same picture, slower; for checking exactly that.
    bool drawAll = false;
};

/// Holds the libraries that draw for bde-view to `threads` (> 0; 0 leaves them at every
/// core): VTK's SMP backend, and Mesa's llvmpipe rasterizer through LP_NUM_THREADS (on one
/// thread it rasterizes on the caller's, with no shader-cache writer beside it). Call it
/// before the first window; docs/architecture.md has the rule it follows.
void holdToThreads(int threads);

/// Throws InputError("cannot open the X display ...") when no X server can be reached:
/// Debian's VTK aborts the process instead of failing, so callers check first.
void requireDisplay();

/// Renders the clouds offscreen at options.width x height and returns the picture.
Image8 renderScreenshot(const std::vector<ViewCloud>& clouds, const ViewOptions& options);

/// Opens an interactive window (trackball camera; keys: see kKeyHelp) and returns when it
/// is closed. `screenshotStem` names the files the `s` key writes (stem-N.png).
void showInteractive(const std::vector<ViewCloud>& clouds, const ViewOptions& options,
                     const std::string& screenshotStem);

/// Mean seconds per frame of an offscreen window of options' size while the camera turns
/// (2 degrees a frame): `moving` as the window draws during a drag (the decimated stand-in
/// of large scenes), `still` as after it (the visible points found again, then drawn).
/// For bde-bench view.
struct FrameTimes {
    double moving = 0, still = 0;
};
FrameTimes timeFrames(const std::vector<ViewCloud>& clouds, const ViewOptions& options, int frames);

/// The interactive keys, as --help and the `h` overlay print them.
extern const char* const kKeyHelp;

/// Median distance from a sample of points to their nearest neighbour (the glyph length's
/// unit); 0 for fewer than two points.
float medianSpacing(const PointCloud& cloud);

}  // namespace bde::view
