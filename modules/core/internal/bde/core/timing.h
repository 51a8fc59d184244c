// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Wall-clock timing for the tools' summaries and the benchmarks: one clock, one helper.

#include <chrono>

namespace bde {

/// The clock every timing in BDE reads (monotonic: unaffected by changes of the date).
using Clock = std::chrono::steady_clock;

/// Seconds from `start` until now.
inline double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace bde
