// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "view_bench.h"

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <thread>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"
#include "bde/view/viewer.h"

#include "bench_clouds.h"
#include "bench_process.h"

// clang-format off: Xlib last (its macros break Eigen)
#include <X11/Xlib.h>
#include <X11/Xutil.h>
// clang-format on

namespace bde::bench {

namespace {

// Every point of the benchmark cloud has this colour, which neither viewer's background
// or decoration has: the first frame is the first screen image that shows it.
constexpr unsigned char kMarker[3] = {255, 0, 255};

struct ChildRun {
    double seconds = 0;
    long peakKiB = 0;  ///< the child's peak resident set
};

pid_t spawn(const std::vector<std::string>& argv) {
    pid_t pid = ::fork();
    if (pid == 0) {
        std::vector<char*> args;
        for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        std::freopen("/dev/null", "w", stdout);
        std::freopen("/dev/null", "w", stderr);
        ::execvp(args[0], args.data());
        ::_exit(127);
    }
    if (pid < 0) throw InternalError("fork failed");
    return pid;
}

ChildRun waitFor(pid_t pid, bde::Clock::time_point start, const std::string& what) {
    int status = 0;
    struct rusage usage {};
    ::wait4(pid, &status, 0, &usage);
    ChildRun run{secondsSince(start), usage.ru_maxrss};
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw InternalError("benchmark command failed: " + what);
    return run;
}

// True when the root window shows a pixel of the marker colour (sampled on a 2-pixel grid:
// the viewers draw points of at least 2 pixels).
bool screenShowsMarker(Display* display) {
    Window root = DefaultRootWindow(display);
    XWindowAttributes attributes;
    XGetWindowAttributes(display, root, &attributes);
    XImage* image =
        XGetImage(display, root, 0, 0, attributes.width, attributes.height, AllPlanes, ZPixmap);
    if (!image) return false;
    bool found = false;
    for (int y = 0; y < image->height && !found; y += 2)
        for (int x = 0; x < image->width && !found; x += 2) {
            const unsigned long p = XGetPixel(image, x, y);
            found = ((p >> 16) & 0xff) == kMarker[0] && ((p >> 8) & 0xff) == kMarker[1] &&
                    (p & 0xff) == kMarker[2];
        }
    XDestroyImage(image);
    return found;
}

// Seconds from starting `argv` to the first screen image with the cloud on it; the viewer
// is then ended. Throws if nothing shows within `limit` seconds.
double timeToFirstFrame(Display* display, const std::vector<std::string>& argv, double limit) {
    const auto start = bde::Clock::now();
    const pid_t pid = spawn(argv);
    double seconds = -1;
    while (secondsSince(start) < limit) {
        if (screenShowsMarker(display)) {
            seconds = secondsSince(start);
            break;
        }
        int status;
        if (::waitpid(pid, &status, WNOHANG) == pid) break;  // ended without a frame
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    // Let the X server drop the window before the next run polls.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    if (seconds < 0) throw InternalError("no frame within the time limit: " + argv[0]);
    return seconds;
}

std::string writeMarkerCloud(const std::string& dir, std::size_t n) {
    PointCloud cloud = wavySurface(n);
    cloud.normals.clear();
    cloud.colors.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i) std::copy_n(kMarker, 3, &cloud.colors[3 * i]);
    const std::string path = dir + "/cloud" + std::to_string(n) + ".pcd";
    io::writeCloud(cloud, path, {io::Format::Pcd, io::Encoding::Binary});
    return path;
}

}  // namespace

std::vector<Result> runViewBench(const ViewBenchOptions& options) {
    Display* display = XOpenDisplay(nullptr);
    if (!display)
        throw UsageError(
            "bde-bench view needs an X display: run it under xvfb-run -a -s "
            "\"-screen 0 1280x1024x24\"");
    const WorkDir work;
    const std::string dir = work.path(), view = options.toolsDir + "/bde-view";
    const bool peer = options.peer && haveTool("pcl_viewer");
    std::vector<Result> results;

    // What bde-view needs without a cloud to speak of: VTK, Mesa, X.
    const std::string tiny = writeMarkerCloud(dir, 1000);
    const auto t0 = bde::Clock::now();
    const long baseKiB =
        waitFor(spawn({view, tiny, "--screenshot", dir + "/s.png", "-q"}), t0, "bde-view").peakKiB;

    for (std::size_t n : options.sizes) {
        const std::string cloud = writeMarkerCloud(dir, n);
        std::vector<double> shot, ownFrame, peerFrame;
        long peakKiB = 0;
        for (int r = 0; r < options.repeat; ++r) {  // interleaved: drift hits all alike
            const auto start = bde::Clock::now();
            const ChildRun run = waitFor(spawn({view, cloud, "--screenshot", dir + "/s.png", "-q"}),
                                         start, "bde-view");
            shot.push_back(run.seconds);
            peakKiB = std::max(peakKiB, run.peakKiB);
            ownFrame.push_back(timeToFirstFrame(display, {view, cloud, "-q"}, 120));
            if (peer) peerFrame.push_back(timeToFirstFrame(display, {"pcl_viewer", cloud}, 300));
        }
        // The cloud itself: 12 bytes of position and 3 of colour per point.
        const double beyond = (double(peakKiB - baseKiB) * 1024.0 - 15.0 * double(n)) / double(n);
        char note[200];
        std::snprintf(note, sizeof note,
                      "%zu points; peak RSS %.0f MB, %.1f bytes/point beyond the cloud", n,
                      peakKiB / 1024.0, beyond);
        const std::string size = std::to_string(n / 1000000) + "M";
        results.push_back({"view", "screenshot_" + size, median(shot), "", 0, note});
        results.push_back({"view", "first_frame_" + size, median(ownFrame), peer ? "pcl" : "",
                           peer ? median(peerFrame) : 0, "window, polled on the X screen"});
        // Frames of a turning camera in-process: during a drag, and once it stops.
        const PointCloud loaded = io::readCloud(cloud);
        const std::vector<view::ViewCloud> clouds{{&loaded, cloud, {}}};
        view::ViewOptions vo;
        const view::FrameTimes frames = view::timeFrames(clouds, vo, 10);
        results.push_back({"view", "moving_frame_" + size, frames.moving, "", 0,
                           "1280x720, the decimated stand-in"});
        results.push_back({"view", "still_frame_" + size, frames.still, "", 0,
                           "1280x720, visible points found and drawn"});
        std::filesystem::remove(cloud);
    }
    XCloseDisplay(display);
    return results;
}

}  // namespace bde::bench
