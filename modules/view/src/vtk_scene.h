// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Private to modules/view: the VTK pipeline of the quick look (VTK's examples' style:
// source -> mapper -> actor -> renderer), one layer per cloud whose point and colour
// arrays VTK wraps without copying, a shared lookup table and legend, normal glyphs, and
// a decimated stand-in per large cloud that is drawn while the camera moves.

#include <vtkActor.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>

#include <vector>

#include "bde/view/viewer.h"

namespace bde::view::detail {

/// The points of one cloud as VTK draws them: all of them (the arrays wrapped), or a
/// subset (`picked`, gathered into own arrays): the visible points of the current view, or
/// the fixed decimated stand-in drawn while the camera moves.
struct PointLayer {
    bool subset = false;
    std::vector<std::uint32_t> picked;  ///< subset: the cloud's indices it shows
    std::vector<float> positions;       ///< subset: their positions
    std::vector<std::uint8_t> rgb;      ///< subset: their colours, when direct
    std::vector<float> scalars;         ///< subset: their scalars, when mapped
    vtkSmartPointer<vtkPolyData> poly;
    vtkSmartPointer<vtkActor> actor;
};

/// Everything drawn for one cloud.
struct CloudActors {
    const ViewCloud* source = nullptr;
    CloudColors colors;  ///< of the whole cloud, in the current mode
    PointLayer shown;    ///< all points, or the visible ones of the last still view
    PointLayer standIn;  ///< while moving (large scenes only; else actor is null)
    vtkSmartPointer<vtkActor> glyphs;
};

/// The renderer with every cloud in it, in one colour mode at a time.
class Scene {
  public:
    Scene(const std::vector<ViewCloud>& clouds, const ViewOptions& options);

    vtkRenderer* renderer() { return renderer_; }
    /// Colours every cloud by `by` (throws UsageError when a cloud lacks what it needs).
    void setColorMode(const ColorBy& by);
    const ColorBy& colorMode() const { return colorBy_; }
    /// The modes the `c` key cycles through: those every cloud can show.
    std::vector<ColorBy> modes() const;
    void setPointSize(float pixels);
    float pointSize() const { return pointSize_; }
    void setNormalsVisible(bool visible);
    bool normalsVisible() const { return normalsVisible_; }
    /// Draws the decimated stand-ins instead of the full clouds (while the camera moves).
    void setMoving(bool moving);
    /// Frames the options' camera, or the bounds of all clouds.
    void resetCamera();
    /// Large scenes: picks the points the current camera shows on a width x height image
    /// (visiblePoints), unless nothing changed since the last call. Small scenes draw all.
    void updateVisible(int width, int height);
    std::size_t pointCount() const;
    std::string title() const;

  private:
    void buildLayer(PointLayer& layer, const CloudActors& actors);
    void pick(PointLayer& layer, const PointCloud& cloud, std::vector<std::uint32_t> picked);
    void colorLayer(PointLayer& layer, const CloudColors& colors);
    void buildGlyphs(CloudActors& actors, float length);
    void updateLegend();
    Eigen::Vector3d shiftOf(const CloudActors& actors) const;

    const ViewOptions options_;
    Eigen::Vector3d origin_;  ///< the first cloud's origin: VTK's world origin
    std::vector<CloudActors> clouds_;
    bool culled_ = false;           ///< draw only the visible points (large scenes)
    double bounds_[6] = {};         ///< of every point, VTK world coordinates
    std::vector<double> lastView_;  ///< what updateVisible last computed for
    vtkNew<vtkRenderer> renderer_;
    vtkNew<vtkLookupTable> lookup_;
    vtkNew<vtkScalarBarActor> legend_;
    ColorBy colorBy_;
    float pointSize_ = 2;
    bool normalsVisible_ = false, moving_ = false;
};

}  // namespace bde::view::detail
