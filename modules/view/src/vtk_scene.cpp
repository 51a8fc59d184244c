// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtk_scene.h"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPointGaussianMapper.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "bde/core/error.h"
#include "bde/render/camera.h"
#include "bde/view/visibility.h"

namespace bde::view::detail {

namespace {

// Scenes above this many points draw only the points the view shows (visibility.h): beyond
// it finding them costs less than drawing all (llvmpipe transforms about 3M points a
// second on one thread).
constexpr std::size_t kDirectPoints = 300000;
// While the camera moves such scenes draw a decimated stand-in of about this many points:
// 0.09 s a frame at 1280 x 720 here, 11 frames a second (docs/performance.md).
constexpr std::size_t kStandInPoints = 100000;
// Default cap on normal glyphs (--normal-every 0).
constexpr std::size_t kMaxGlyphs = 200000;

// Control points of the continuous maps, 8-bit sRGB at evenly spaced stops.
// Viridis (van der Walt and Smith, matplotlib) for plain scalars.
constexpr unsigned char kViridis[][3] = {
    {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
// Errors: ColorBrewer RdYlBu reversed, so that agreement is a calm blue and disagreement
// stands out in red.
constexpr unsigned char kErrorMap[][3] = {
    {49, 54, 149}, {116, 173, 209}, {254, 224, 144}, {244, 109, 67}, {165, 0, 38}};

template <std::size_t N>
void fillLookup(vtkLookupTable* lut, const unsigned char (&stops)[N][3]) {
    constexpr int kEntries = 256;
    lut->SetNumberOfTableValues(kEntries);
    for (int e = 0; e < kEntries; ++e) {
        const double t = double(e) / (kEntries - 1) * (N - 1);
        const std::size_t a = std::min<std::size_t>(std::size_t(t), N - 2);
        const double f = t - double(a);
        double rgba[4] = {0, 0, 0, 1};
        for (int c = 0; c < 3; ++c) rgba[c] = ((1 - f) * stops[a][c] + f * stops[a + 1][c]) / 255.0;
        lut->SetTableValue(e, rgba);
    }
}

// A VTK array over memory BDE owns (save = 1: VTK never frees or copies it).
template <typename VtkArray, typename T>
vtkSmartPointer<VtkArray> wrapArray(const T* data, std::size_t tuples, int components,
                                    const char* name) {
    auto array = vtkSmartPointer<VtkArray>::New();
    array->SetNumberOfComponents(components);
    array->SetArray(const_cast<T*>(data), vtkIdType(tuples) * components, 1);
    array->SetName(name);
    return array;
}

// Points drawn as screen-space squares of the actor's point size without any cell array
// (vtkPointGaussianMapper at scale 0 draws every point of the poly data as GL_POINTS), so
// a cloud costs VTK nothing per point beyond the vertex buffer.
vtkSmartPointer<vtkActor> pointActor(vtkPolyData* poly) {
    vtkNew<vtkPointGaussianMapper> mapper;
    mapper->SetInputData(poly);
    mapper->SetScaleFactor(0.0);
    mapper->EmissiveOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->LightingOff();  // colours exactly as given
    return actor;
}

}  // namespace

Scene::Scene(const std::vector<ViewCloud>& clouds, const ViewOptions& options)
    : options_(options), pointSize_(options.pointSize), normalsVisible_(options.normals) {
    if (clouds.empty()) throw InternalError("bde-view: no cloud to show");
    origin_ = clouds.front().cloud->origin;
    renderer_->SetBackground(options.background.x(), options.background.y(),
                             options.background.z());
    clouds_.resize(clouds.size());
    std::size_t total = 0;
    Eigen::AlignedBox3d box;
    for (std::size_t k = 0; k < clouds.size(); ++k) {
        clouds_[k].source = &clouds[k];
        total += clouds[k].cloud->size();
        const Eigen::AlignedBox3f b = clouds[k].cloud->bounds();
        if (!b.isEmpty()) {
            box.extend(b.min().cast<double>() + shiftOf(clouds_[k]));
            box.extend(b.max().cast<double>() + shiftOf(clouds_[k]));
        }
    }
    for (int a = 0; a < 3; ++a) {
        bounds_[2 * a] = box.isEmpty() ? 0 : box.min()[a];
        bounds_[2 * a + 1] = box.isEmpty() ? 0 : box.max()[a];
    }
    culled_ = total > kDirectPoints && !options.drawAll;
    const std::size_t standInStep =
        total > kStandInPoints ? (total + kStandInPoints - 1) / kStandInPoints : 0;
    for (CloudActors& actors : clouds_) {
        const PointCloud& cloud = *actors.source->cloud;
        actors.shown.subset = culled_;
        buildLayer(actors.shown, actors);
        if (standInStep > 0) {
            actors.standIn.subset = true;
            buildLayer(actors.standIn, actors);
            std::vector<std::uint32_t> picked;
            for (std::size_t i = 0; i < cloud.size(); i += standInStep)
                picked.push_back(std::uint32_t(i));
            pick(actors.standIn, cloud, std::move(picked));
            actors.standIn.actor->VisibilityOff();
        }
        if (options.normals && cloud.hasNormals())
            buildGlyphs(actors, options.normalScale > 0 ? options.normalScale
                                                        : 2.0f * medianSpacing(cloud));
    }
    legend_->SetLookupTable(lookup_);
    legend_->SetNumberOfLabels(5);
    legend_->SetLabelFormat("%.3g");
    legend_->SetPosition(0.86, 0.1);
    legend_->SetWidth(0.1);
    legend_->SetHeight(0.8);
    legend_->UnconstrainedFontSizeOn();
    legend_->GetTitleTextProperty()->SetFontSize(16);
    legend_->GetLabelTextProperty()->SetFontSize(14);
    legend_->VisibilityOff();
    renderer_->AddActor2D(legend_);
    setColorMode(options.colorBy);
    setPointSize(pointSize_);
}

Eigen::Vector3d Scene::shiftOf(const CloudActors& actors) const {
    return actors.source->cloud->origin - origin_;
}

void Scene::buildLayer(PointLayer& layer, const CloudActors& actors) {
    const PointCloud& cloud = *actors.source->cloud;
    layer.poly = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    if (!layer.subset)
        points->SetData(wrapArray<vtkFloatArray>(cloud.positions.data(), cloud.size(), 3, "xyz"));
    layer.poly->SetPoints(points);
    layer.actor = pointActor(layer.poly);
    const Eigen::Vector3d shift = shiftOf(actors);
    layer.actor->SetPosition(shift.x(), shift.y(), shift.z());
    renderer_->AddActor(layer.actor);
}

void Scene::pick(PointLayer& layer, const PointCloud& cloud, std::vector<std::uint32_t> picked) {
    layer.picked = std::move(picked);
    layer.positions.resize(3 * layer.picked.size());
    for (std::size_t j = 0; j < layer.picked.size(); ++j)
        std::copy_n(&cloud.positions[3 * std::size_t(layer.picked[j])], 3, &layer.positions[3 * j]);
    layer.poly->GetPoints()->SetData(
        wrapArray<vtkFloatArray>(layer.positions.data(), layer.picked.size(), 3, "xyz"));
}

void Scene::colorLayer(PointLayer& layer, const CloudColors& colors) {
    const std::uint8_t* rgb = colors.rgb;
    const float* scalars = colors.scalars;
    const std::size_t n = std::size_t(layer.poly->GetNumberOfPoints());
    if (layer.subset && rgb) {
        layer.rgb.resize(3 * n);
        for (std::size_t j = 0; j < n; ++j)
            std::copy_n(rgb + 3 * std::size_t(layer.picked[j]), 3, &layer.rgb[3 * j]);
        rgb = layer.rgb.data();
    }
    if (layer.subset && scalars) {
        layer.scalars.resize(n);
        for (std::size_t j = 0; j < n; ++j) layer.scalars[j] = scalars[layer.picked[j]];
        scalars = layer.scalars.data();
    }
    auto* mapper = vtkMapper::SafeDownCast(layer.actor->GetMapper());
    vtkPointData* data = layer.poly->GetPointData();
    data->SetScalars(nullptr);
    if (rgb) {
        data->SetScalars(wrapArray<vtkUnsignedCharArray>(rgb, n, 3, "rgb"));
        mapper->ScalarVisibilityOn();
        mapper->SetColorModeToDirectScalars();
    } else if (scalars) {
        data->SetScalars(wrapArray<vtkFloatArray>(scalars, n, 1, "value"));
        mapper->ScalarVisibilityOn();
        mapper->SetColorModeToMapScalars();
        mapper->SetLookupTable(lookup_);
        mapper->UseLookupTableScalarRangeOn();
    } else {
        mapper->ScalarVisibilityOff();
        layer.actor->GetProperty()->SetColor(colors.solid[0] / 255.0, colors.solid[1] / 255.0,
                                             colors.solid[2] / 255.0);
    }
    layer.poly->Modified();
}

void Scene::setColorMode(const ColorBy& by) {
    for (std::size_t k = 0; k < clouds_.size(); ++k) {
        CloudActors& actors = clouds_[k];
        const ViewCloud& vc = *actors.source;
        actors.colors = colorsOf(*vc.cloud, by, k,
                                 vc.errorDegrees.empty() ? nullptr : &vc.errorDegrees, vc.name);
    }
    colorBy_ = by;
    updateLegend();
    for (CloudActors& actors : clouds_) {
        colorLayer(actors.shown, actors.colors);
        if (actors.standIn.actor) colorLayer(actors.standIn, actors.colors);
    }
}

void Scene::updateVisible(int width, int height) {
    if (!culled_ || moving_) return;
    vtkCamera* camera = renderer_->GetActiveCamera();
    std::vector<double> view(camera->GetPosition(), camera->GetPosition() + 3);
    view.insert(view.end(), camera->GetFocalPoint(), camera->GetFocalPoint() + 3);
    view.insert(view.end(), camera->GetViewUp(), camera->GetViewUp() + 3);
    view.insert(view.end(), camera->GetWindowCenter(), camera->GetWindowCenter() + 2);
    view.insert(view.end(), {camera->GetViewAngle(), camera->GetParallelScale(),
                             double(camera->GetParallelProjection()), double(width), double(height),
                             double(pointSize_)});
    if (view == lastView_) return;
    lastView_ = view;
    // The clipping planes of every point, not only of those drawn last time.
    renderer_->ResetCameraClippingRange(bounds_);
    vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(double(width) / height, -1, 1);
    Eigen::Matrix4d worldToClip;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) worldToClip(r, c) = m->GetElement(r, c);
    std::vector<VisibilityInput> inputs;
    for (const CloudActors& a : clouds_)
        inputs.push_back({a.source->cloud->positions.data(), a.source->cloud->size(), shiftOf(a)});
    std::vector<std::vector<std::uint32_t>> visible =
        visiblePoints(inputs, worldToClip, width, height, pointSize_);
    for (std::size_t k = 0; k < clouds_.size(); ++k) {
        pick(clouds_[k].shown, *clouds_[k].source->cloud, std::move(visible[k]));
        colorLayer(clouds_[k].shown, clouds_[k].colors);
    }
}

void Scene::updateLegend() {
    std::vector<const CloudColors*> colors;
    for (const CloudActors& a : clouds_) colors.push_back(&a.colors);
    const bool scalar = std::any_of(colors.begin(), colors.end(),
                                    [](const CloudColors* c) { return c->scalars != nullptr; });
    legend_->SetVisibility(scalar && options_.legend);
    if (!scalar) return;
    double lo = 0, hi = 1;
    std::vector<std::size_t> counts;
    for (const CloudActors& a : clouds_) counts.push_back(a.source->cloud->size());
    if (options_.range && colorBy_.mode != ColorMode::Object) {
        lo = options_.range->first;
        hi = options_.range->second;
    } else {
        scalarRange(colors, counts, colorBy_.mode, lo, hi);
    }
    lookup_->SetNanColor(0.5, 0.5, 0.5, 1.0);
    lookup_->ResetAnnotations();
    if (colorBy_.mode == ColorMode::Object) {
        // One colour per object, named in the legend.
        const PointCloud& first = *clouds_.front().source->cloud;
        const int count = int(hi) + 1;
        lookup_->IndexedLookupOn();
        lookup_->SetNumberOfTableValues(count);
        for (int o = 0; o < count; ++o) {
            std::uint8_t rgb[3];
            paletteColor(std::size_t(o), rgb);
            lookup_->SetTableValue(o, rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0, 1.0);
            const std::string name =
                std::size_t(o) < first.objects.size() && !first.objects[o].name.empty()
                    ? first.objects[o].name
                    : "object " + std::to_string(o);
            lookup_->SetAnnotation(vtkVariant(o), name);
        }
    } else {
        lookup_->IndexedLookupOff();
        if (colorBy_.mode == ColorMode::Error)
            fillLookup(lookup_, kErrorMap);
        else
            fillLookup(lookup_, kViridis);
    }
    lookup_->SetTableRange(lo, hi);
    lookup_->Build();
    legend_->SetTitle(colors.front()->title.c_str());
}

void Scene::buildGlyphs(CloudActors& actors, float length) {
    const Eigen::Vector3d shift = shiftOf(actors);
    const PointCloud& cloud = *actors.source->cloud;
    const std::size_t n = cloud.size();
    const std::size_t every = options_.normalEvery > 0
                                  ? options_.normalEvery
                                  : std::max<std::size_t>(1, (n + kMaxGlyphs - 1) / kMaxGlyphs);
    // A segment from each point along its normal, dark at the point and bright at the tip:
    // which side an oriented normal points to is visible at a glance.
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkUnsignedCharArray> shade;
    shade->SetNumberOfComponents(3);
    shade->SetName("shade");
    for (std::size_t i = 0; i < n; i += every) {
        const float* p = &cloud.positions[3 * i];
        const float* q = &cloud.normals[3 * i];
        if (!std::isfinite(q[0])) continue;
        const vtkIdType a = points->InsertNextPoint(p[0], p[1], p[2]);
        points->InsertNextPoint(p[0] + length * q[0], p[1] + length * q[1], p[2] + length * q[2]);
        const vtkIdType segment[2] = {a, a + 1};
        lines->InsertNextCell(2, segment);
        shade->InsertNextTypedTuple(std::array<unsigned char, 3>{40, 60, 140}.data());
        shade->InsertNextTypedTuple(std::array<unsigned char, 3>{255, 255, 255}.data());
    }
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(points);
    poly->SetLines(lines);
    poly->GetPointData()->SetScalars(shade);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    mapper->SetColorModeToDirectScalars();
    actors.glyphs = vtkSmartPointer<vtkActor>::New();
    actors.glyphs->SetMapper(mapper);
    actors.glyphs->GetProperty()->LightingOff();
    actors.glyphs->SetPosition(shift.x(), shift.y(), shift.z());
    actors.glyphs->SetVisibility(normalsVisible_);
    renderer_->AddActor(actors.glyphs);
}

std::vector<ColorBy> Scene::modes() const {
    std::vector<ColorBy> common;
    for (std::size_t k = 0; k < clouds_.size(); ++k) {
        const ViewCloud& vc = *clouds_[k].source;
        std::vector<ColorBy> mine = availableModes(*vc.cloud, !vc.errorDegrees.empty());
        if (k == 0) {
            common = mine;
            continue;
        }
        common.erase(std::remove_if(common.begin(), common.end(),
                                    [&](const ColorBy& m) {
                                        return std::none_of(
                                            mine.begin(), mine.end(), [&](const ColorBy& x) {
                                                return x.mode == m.mode && x.field == m.field;
                                            });
                                    }),
                     common.end());
    }
    return common;
}

void Scene::setPointSize(float pixels) {
    pointSize_ = std::clamp(pixels, 1.0f, 64.0f);
    for (CloudActors& a : clouds_) {
        a.shown.actor->GetProperty()->SetPointSize(pointSize_);
        if (a.standIn.actor) a.standIn.actor->GetProperty()->SetPointSize(pointSize_ + 1);
    }
}

void Scene::setNormalsVisible(bool visible) {
    normalsVisible_ = visible;
    for (CloudActors& a : clouds_)
        if (a.glyphs) a.glyphs->SetVisibility(visible && !moving_);
}

void Scene::setMoving(bool moving) {
    moving_ = moving;
    for (CloudActors& a : clouds_) {
        if (!a.standIn.actor) continue;
        a.standIn.actor->SetVisibility(moving);
        a.shown.actor->SetVisibility(!moving);
    }
    setNormalsVisible(normalsVisible_);
}

void Scene::resetCamera() {
    vtkCamera* camera = renderer_->GetActiveCamera();
    if (options_.camera) {
        const ViewCamera& c = *options_.camera;
        const Eigen::Vector3d p = c.position - origin_, f = c.focalPoint - origin_;
        camera->SetPosition(p.x(), p.y(), p.z());
        camera->SetFocalPoint(f.x(), f.y(), f.z());
        camera->SetViewUp(c.up.x(), c.up.y(), c.up.z());
        camera->SetViewAngle(c.angleY);
        camera->SetParallelProjection(c.orthoHeight.has_value());
        if (c.orthoHeight) camera->SetParallelScale(*c.orthoHeight / 2);
        camera->OrthogonalizeViewUp();
        renderer_->ResetCameraClippingRange(bounds_);
        return;
    }
    // Framed as bde-render frames a scene without <camera> (render::frameCamera: from the
    // first cloud's depth camera or sensor when it has one, else down -z with y up).
    Eigen::AlignedBox3f box;
    box.extend(Eigen::Vector3f(float(bounds_[0]), float(bounds_[2]), float(bounds_[4])));
    box.extend(Eigen::Vector3f(float(bounds_[1]), float(bounds_[3]), float(bounds_[5])));
    // The first cloud's sensor in the scene's coordinates (relative to origin_).
    PointCloud sensor = selectPoints(*clouds_.front().source->cloud, {});
    sensor.viewpoint.position -= origin_.cast<float>();
    const CameraDesc c = render::frameCamera({}, box, options_.width, options_.height, &sensor);
    camera->SetFocalPoint(c.lookAt.x(), c.lookAt.y(), c.lookAt.z());
    camera->SetPosition(c.position.x(), c.position.y(), c.position.z());
    camera->SetViewUp(c.up.x(), c.up.y(), c.up.z());
    // VTK's angle is the vertical one; its window centre moves the image in normalized
    // device coordinates, which the lens shift gives in the image plane's units.
    const render::Camera lens(c, options_.width, options_.height);
    const double tanX = std::tan(lens.angleX() * M_PI / 360),
                 tanY = std::tan(lens.angleY() * M_PI / 360);
    const double larger = 2 * (options_.width >= options_.height ? tanX : tanY);
    camera->SetViewAngle(lens.angleY());
    camera->SetWindowCenter(c.shift.x() * larger / tanX, c.shift.y() * larger / tanY);
    camera->SetParallelProjection(false);
    renderer_->ResetCameraClippingRange(bounds_);  // all points, not only those drawn last
}

std::size_t Scene::pointCount() const {
    std::size_t n = 0;
    for (const CloudActors& a : clouds_) n += a.source->cloud->size();
    return n;
}

std::string Scene::title() const {
    std::string t = "bde-view: ";
    for (std::size_t k = 0; k < clouds_.size(); ++k)
        t += (k ? ", " : "") + clouds_[k].source->name + " (" +
             std::to_string(clouds_[k].source->cloud->size()) + " points)";
    return t;
}

}  // namespace bde::view::detail
