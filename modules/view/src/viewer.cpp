// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/view/viewer.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkImageData.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkSMPTools.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include "bde/core/error.h"
#include "bde/core/timing.h"
#include "bde/io/image_io.h"
#include "bde/kdtree/point_tree.h"

#include "vtk_scene.h"

namespace bde::view {

const char* const kKeyHelp =
    "h      show or hide this help\n"
    "c / C  next / previous colour mode\n"
    "+ / -  larger / smaller points\n"
    "n      normals on / off\n"
    "r      reset the camera\n"
    "s      screenshot to bde-view-N.png\n"
    "q, Esc quit\n"
    "mouse  left: rotate, middle or shift-left: pan, wheel or right: zoom";

namespace {

// The pixels of the window's last frame, top row first (VTK's rows start at the bottom).
Image8 grabFrame(vtkRenderWindow* window) {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();  // the frame just rendered, not another
    grab->Update();
    vtkImageData* image = grab->GetOutput();
    int dims[3];
    image->GetDimensions(dims);
    auto* pixels = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
    if (!pixels || pixels->GetNumberOfComponents() != 3)
        throw InternalError("bde-view: VTK returned no RGB frame");
    Image8 out(dims[0], dims[1]);
    const std::size_t row = 3 * std::size_t(dims[0]);
    for (int y = 0; y < dims[1]; ++y)
        std::copy_n(pixels->GetPointer(0) + row * std::size_t(dims[1] - 1 - y), row,
                    out.rgb.data() + row * std::size_t(y));
    return out;
}

// The trackball camera with bde-view's keys instead of VTK's defaults (whose w, s, 3 and
// j would switch to wireframe, surface, stereo and joystick without a word).
class KeyStyle : public vtkInteractorStyleTrackballCamera {
  public:
    static KeyStyle* New();
    vtkTypeMacro(KeyStyle, vtkInteractorStyleTrackballCamera);
    std::function<void(char, const std::string&)> onKey;
    void OnChar() override {
        vtkRenderWindowInteractor* rwi = GetInteractor();
        if (onKey) onKey(rwi->GetKeyCode(), rwi->GetKeySym() ? rwi->GetKeySym() : "");
    }
};
vtkStandardNewMacro(KeyStyle);

// The interactive session: key handling, the help overlay, decimation while moving.
class Session {
  public:
    Session(detail::Scene& scene, vtkRenderWindow* window, vtkRenderWindowInteractor* interactor,
            std::string stem)
        : scene_(scene),
          window_(window),
          interactor_(interactor),
          stem_(std::move(stem)),
          modes_(scene.modes()) {
        help_->SetInput(kKeyHelp);
        help_->GetTextProperty()->SetFontFamilyToCourier();
        help_->GetTextProperty()->SetFontSize(16);
        help_->SetDisplayPosition(12, 40);
        help_->VisibilityOff();
        status_->GetTextProperty()->SetFontSize(14);
        status_->SetDisplayPosition(12, 10);
        scene.renderer()->AddActor2D(help_);
        scene.renderer()->AddActor2D(status_);
        updateStatus();
    }

    void key(char code, const std::string& sym) {
        if (code == 'q' || code == 'e' || sym == "Escape") {
            interactor_->TerminateApp();
            return;
        }
        if (code == 'h') help_->SetVisibility(!help_->GetVisibility());
        if (code == 'c' || code == 'C') cycleColors(code == 'c' ? 1 : -1);
        if (code == '+' || code == '=') scene_.setPointSize(scene_.pointSize() + 1);
        if (code == '-') scene_.setPointSize(scene_.pointSize() - 1);
        if (code == 'n') scene_.setNormalsVisible(!scene_.normalsVisible());
        if (code == 'r') scene_.resetCamera();
        if (code == 's') screenshot();
        updateStatus();
        window_->Render();
    }
    void startMoving() { scene_.setMoving(true); }
    // Before every frame: a still view draws the points it shows (visibility.h).
    void beforeFrame() {
        const int* size = window_->GetSize();
        scene_.updateVisible(size[0], size[1]);
    }
    void stopMoving() {
        scene_.setMoving(false);
        window_->Render();
    }

  private:
    void cycleColors(int step) {
        if (modes_.empty()) return;
        const ColorBy current = scene_.colorMode();
        std::size_t at = 0;
        for (std::size_t k = 0; k < modes_.size(); ++k)
            if (modes_[k].mode == current.mode && modes_[k].field == current.field) at = k;
        at = (at + modes_.size() + std::size_t(int(modes_.size()) + step)) % modes_.size();
        scene_.setColorMode(modes_[at]);
    }
    void screenshot() {
        const std::string path = stem_ + "-" + std::to_string(++shots_) + ".png";
        help_->VisibilityOff();
        status_->VisibilityOff();
        window_->Render();
        io::writePng(grabFrame(window_), path);
        status_->VisibilityOn();
        std::fprintf(stderr, "bde-view: wrote %s\n", path.c_str());
    }
    void updateStatus() {
        status_->SetInput(("colour: " + toString(scene_.colorMode()) + "   point size " +
                           std::to_string(int(scene_.pointSize())) + "   h: keys")
                              .c_str());
    }

    detail::Scene& scene_;
    vtkRenderWindow* window_;
    vtkRenderWindowInteractor* interactor_;
    std::string stem_;
    std::vector<ColorBy> modes_;
    vtkNew<vtkTextActor> help_, status_;
    int shots_ = 0;
};

}  // namespace

void holdToThreads(int threads) {
    if (threads <= 0) return;
    vtkSMPTools::Initialize(threads);
    // llvmpipe starts LP_NUM_THREADS rasterizers (0: none, the caller draws) and, unless
    // the disk cache is off, a thread writing compiled shaders to ~/.cache.
    const std::string rasterizers = std::to_string(threads == 1 ? 0 : threads);
    ::setenv("LP_NUM_THREADS", rasterizers.c_str(), 1);
    if (threads == 1) ::setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
}

Image8 renderScreenshot(const std::vector<ViewCloud>& clouds, const ViewOptions& options) {
    detail::Scene scene(clouds, options);
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->AddRenderer(scene.renderer());
    window->SetSize(options.width, options.height);
    window->SetMultiSamples(0);  // exact colours: no blending at point edges
    scene.resetCamera();
    scene.updateVisible(options.width, options.height);
    window->Render();
    return grabFrame(window);
}

FrameTimes timeFrames(const std::vector<ViewCloud>& clouds, const ViewOptions& options,
                      int frames) {
    detail::Scene scene(clouds, options);
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->AddRenderer(scene.renderer());
    window->SetSize(options.width, options.height);
    scene.resetCamera();
    scene.updateVisible(options.width, options.height);
    window->Render();  // uploads and compiles outside the timing
    FrameTimes t;
    for (bool moving : {true, false}) {
        scene.setMoving(moving);
        window->Render();
        const auto start = bde::Clock::now();
        for (int f = 0; f < frames; ++f) {
            scene.renderer()->GetActiveCamera()->Azimuth(2.0);
            scene.updateVisible(options.width, options.height);
            window->Render();
        }
        const double seconds = secondsSince(start);
        (moving ? t.moving : t.still) = seconds / frames;
    }
    return t;
}

void showInteractive(const std::vector<ViewCloud>& clouds, const ViewOptions& options,
                     const std::string& screenshotStem) {
    detail::Scene scene(clouds, options);
    vtkNew<vtkRenderWindow> window;
    window->AddRenderer(scene.renderer());
    window->SetSize(options.width, options.height);
    window->SetWindowName(scene.title().c_str());
    vtkNew<vtkRenderWindowInteractor> interactor;
    interactor->SetRenderWindow(window);
    vtkNew<KeyStyle> style;
    interactor->SetInteractorStyle(style);
    Session session(scene, window, interactor, screenshotStem);
    style->onKey = [&](char code, const std::string& sym) { session.key(code, sym); };
    style->AddObserver(vtkCommand::StartInteractionEvent, &session, &Session::startMoving);
    style->AddObserver(vtkCommand::EndInteractionEvent, &session, &Session::stopMoving);
    scene.renderer()->AddObserver(vtkCommand::StartEvent, &session, &Session::beforeFrame);
    scene.resetCamera();
    window->Render();
    window->SetWindowName(scene.title().c_str());
    interactor->Start();
}

float medianSpacing(const PointCloud& cloud) {
    const kdtree::PointTree tree = kdtree::buildPointTree(cloud.positions.data(), cloud.size());
    constexpr std::size_t kSample = 10000;  // queries; the tree holds every point
    return kdtree::medianNeighbourDistance(tree, cloud.positions.data(), cloud.size(),
                                           std::max<std::size_t>(1, cloud.size() / kSample));
}

}  // namespace bde::view
