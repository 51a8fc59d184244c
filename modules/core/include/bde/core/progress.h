// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// How a long operation says how far it is: the library calls a Progress with the fraction
// done; the tools draw it as a bar (tools/common/progress_bar.h), a GUI may draw it as it
// likes. Reporting is coarse (a few hundred calls over an operation at most) and always on
// the thread that started the operation, so a Progress never needs to be thread-safe.
// A Progress may throw to stop the operation (a GUI's cancel button, Ctrl-C in Python):
// the operation ends with that exception, soon, having written nothing it promised.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <thread>
#include <utility>

#include "bde/core/threads.h"

namespace bde {

/// Called with the fraction done, in [0, 1], rising: 0 when the work starts, 1 at the end.
/// Empty: no reports.
using Progress = std::function<void(double fraction)>;

/// The part [from, to] of `whole` (a phase of a longer operation): the phase's fraction f
/// is reported to `whole` as from + f (to - from). Empty when `whole` is.
inline Progress progressPart(const Progress& whole, double from, double to) {
    if (!whole) return {};
    return [whole, from, to](double f) { whole(from + f * (to - from)); };
}

/// Counts the items of an operation done so far and reports the fraction to a Progress:
/// 0 when made, then every 1/256 of the total. Loops on one thread call reached(i); parallel loops
/// call add(count) from any thread, and reports are made only by the thread that made the meter
/// (OpenMP's master thread is the one that entered the parallel region).
/// When the Progress throws outside a parallel region the exception leaves at once; inside
/// one (which no exception may leave) it is kept: stopped() turns true, so that the loop
/// skips the items left, and rethrowIfStopped() or finish() after the region throws it.
class ProgressMeter {
  public:
    ProgressMeter(Progress progress, std::size_t total)
        : progress_(std::move(progress)),
          total_(std::max<std::size_t>(total, 1)),
          step_(std::max<std::size_t>(total_ / 256, 1)),
          next_(step_),
          owner_(std::this_thread::get_id()) {
        if (progress_) progress_(0.0);
    }

    /// `done` items are finished (a loop's index, on the meter's thread). Cheap to call per
    /// item: a comparison unless a report is due.
    void reached(std::size_t done) {
        if (done < next_ || !progress_ || stopped()) return;
        next_ = done + step_;
        try {
            progress_(std::min(1.0, double(done) / double(total_)));
        } catch (...) {
            if (!inParallelRegion()) throw;
            failure_ = std::current_exception();
            stopped_.store(true, std::memory_order_relaxed);
        }
    }

    /// `count` more items are finished, on any thread. Call per chunk of items, not per
    /// item (it is an atomic addition).
    void add(std::size_t count) {
        if (!progress_) return;
        const std::size_t done = done_.fetch_add(count, std::memory_order_relaxed) + count;
        if (std::this_thread::get_id() == owner_) reached(done);
    }

    /// Whether the Progress threw inside a parallel region: the items left are to be skipped.
    /// Any thread; an atomic load.
    bool stopped() const { return stopped_.load(std::memory_order_relaxed); }

    /// After a parallel region: throws what the Progress threw in it, if it did.
    void rethrowIfStopped() {
        if (stopped()) std::rethrow_exception(failure_);
    }

    /// The operation is over: throws what the Progress threw, else reports 1.
    void finish() {
        rethrowIfStopped();
        if (progress_) progress_(1.0);
    }

  private:
    Progress progress_;
    std::size_t total_, step_, next_;
    std::atomic<std::size_t> done_{0};
    std::thread::id owner_;
    std::atomic<bool> stopped_{false};
    std::exception_ptr failure_;  // written by the owner before stopped_ is set
};

}  // namespace bde
