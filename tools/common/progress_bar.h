// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The tools' progress bars: one line per long phase on stderr,
//   "\r<tool>: <phase> [###########...................]  37%  2.1 s, ETA 3.6 s"
// redrawn at each percent and ended with a newline. With --progress every phase draws
// from its start (for logs and tests); on a terminal a phase draws once it has run half a
// second, so quick phases and small files stay quiet; -q or a stderr that is not a
// terminal without --progress: nothing.
// --progress=lines is the form for programs (the Blender add-on, job schedulers): one
// line per percent and phase, "progress 0.42 rendering", never redrawn, no bar, no times.

#include <cstdio>
#include <memory>
#include <string>

#include "bde/core/progress.h"
#include "bde/core/timing.h"

namespace bde::tool {

/// The bar whose line is unfinished (null: none), so that an error or another phase's bar
/// starts on a line of its own.
inline const void*& progressLineOwner() {
    static const void* owner = nullptr;
    return owner;
}

/// Ends an unfinished bar's line (before an error message or another bar).
inline void endProgressLine() {
    if (!progressLineOwner()) return;
    std::fputc('\n', stderr);
    progressLineOwner() = nullptr;
}

class ProgressBar {
  public:
    /// `delay`: seconds the phase runs before the bar first draws.
    ProgressBar(std::string tool, std::string phase, double delay)
        : tool_(std::move(tool)), phase_(std::move(phase)), delay_(delay) {}

    void operator()(double fraction) {
        if (finished_) return;
        if (!started_) {  // the phase's clock starts at its first report
            start_ = Clock::now();
            started_ = true;
        }
        const double t = secondsSince(start_);
        const bool last = fraction >= 1;
        if (!drawn_ && t < delay_) {
            if (last) finished_ = true;  // over before it was worth a bar
            return;
        }
        if (!last && drawn_ && fraction - lastDrawn_ < 0.01) return;
        draw(fraction, t);
        if (last) {
            endProgressLine();
            finished_ = true;
        }
    }

  private:
    void draw(double fraction, double t) {
        if (progressLineOwner() != this) endProgressLine();  // phases interleave (objects)
        constexpr int kWidth = 30;
        std::string bar(std::size_t(fraction * kWidth), '#');
        bar.resize(kWidth, '.');
        const double eta = fraction > 0 ? t * (1 - fraction) / fraction : 0;
        std::fprintf(stderr, "\r%s: %s [%s] %3d%%  %.1f s, ETA %.1f s ", tool_.c_str(),
                     phase_.c_str(), bar.c_str(), int(100 * fraction), t, eta);
        std::fflush(stderr);
        drawn_ = true;
        lastDrawn_ = fraction;
        progressLineOwner() = this;
    }

    std::string tool_, phase_;
    double delay_;
    Clock::time_point start_;
    bool started_ = false, drawn_ = false, finished_ = false;
    double lastDrawn_ = 0;
};

/// The machine-readable form: "progress <fraction> <phase>" lines on stderr, the first at
/// the phase's start (0.00), one at each hundredth after, the last at 1.00. Every line
/// ends with a newline and is flushed, so a reader never sees half a line.
class ProgressLines {
  public:
    explicit ProgressLines(std::string phase) : phase_(std::move(phase)) {}

    void operator()(double fraction) {
        const int hundredths = int(fraction * 100);
        if (hundredths <= last_) return;
        last_ = hundredths;
        endProgressLine();  // a bar of another kind never shares the line
        std::fprintf(stderr, "progress %.2f %s\n", hundredths / 100.0, phase_.c_str());
        std::fflush(stderr);
    }

  private:
    std::string phase_;
    int last_ = -1;
};

/// How a tool reports its phases: `automatic` (bars on a terminal), `bars` (--progress:
/// always bars), `lines` (--progress=lines).
enum class ProgressStyle { automatic, bars, lines };

/// The --progress option's value: "" (not given), "true" or "bars" (given), "lines".
inline ProgressStyle progressStyle(const std::string& value) {
    if (value == "lines") return ProgressStyle::lines;
    return value.empty() ? ProgressStyle::automatic : ProgressStyle::bars;
}

/// The bars of one run of a tool: off, on a terminal, or always (--progress), or lines.
class ProgressBars {
  public:
    /// `style`: from --progress; `quiet`: -q given (wins); `terminal`: stderr is one.
    ProgressBars(std::string tool, ProgressStyle style, bool quiet, bool terminal)
        : tool_(std::move(tool)),
          style_(style),
          enabled_(!quiet && (style != ProgressStyle::automatic || terminal)) {}

    /// A Progress drawing the bar (or the lines) of `phase` ("reading", "estimating
    /// normals"); empty when bars are off. The bar's clock starts at the phase's first report.
    Progress phase(const std::string& phase) const {
        if (!enabled_) return {};
        if (style_ == ProgressStyle::lines) {
            auto lines = std::make_shared<ProgressLines>(phase);
            return [lines](double fraction) { (*lines)(fraction); };
        }
        const double delay = style_ == ProgressStyle::bars ? 0.0 : kTerminalDelay;
        auto bar = std::make_shared<ProgressBar>(tool_, phase, delay);
        return [bar](double fraction) { (*bar)(fraction); };
    }

  private:
    static constexpr double kTerminalDelay = 0.5;
    std::string tool_;
    ProgressStyle style_;
    bool enabled_;
};

}  // namespace bde::tool
