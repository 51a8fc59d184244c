// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Two halves of a tree build at once, one as an OpenMP task: the one place the builds'
// task rule is written. Private to modules/kdtree.

#include <exception>

namespace bde::kdtree::detail {

/// Runs `task` as an OpenMP task and `here` on this thread, waits for both, then rethrows
/// the first failure (this thread's first). Neither exception may leave early: one from a
/// task would end the process, and one from `here` would leave this frame, and what the
/// task still uses, while the task runs (a progress callback that throws mid-build).
template <class Task, class Here>
void bothAtOnce(const Task& task, const Here& here) {
    std::exception_ptr taskFailure, hereFailure;
#pragma omp task default(shared)
    {
        try {
            task();
        } catch (...) {
            taskFailure = std::current_exception();
        }
    }
    try {
        here();
    } catch (...) {
        hereFailure = std::current_exception();
    }
#pragma omp taskwait
    if (hereFailure) std::rethrow_exception(hereFailure);
    if (taskFailure) std::rethrow_exception(taskFailure);
}

}  // namespace bde::kdtree::detail
