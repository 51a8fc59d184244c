// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// BDE's one thread rule. Every parallel phase (the k-d tree, BVH and SAH builds and their
// packing, normal fits, orientation, auto radii, the render's pixels, the denoiser,
// bde-view's visibility pass) starts an OpenMP team of the calling thread's size,
// omp_get_max_threads(): what OMP_NUM_THREADS or omp_set_num_threads set, or a
// ThreadBudget in scope. No phase names a thread count of its own. An options struct's
// `threads` field (NormalOptions, RenderSettings) is a ThreadBudget for that one call,
// and each tool's --threads is one for its whole run.

namespace bde {

/// The number of threads a parallel phase started now on this thread would run on.
int threadBudget();

/// Sets this thread's budget from here on; 0 leaves it (every core, or OMP_NUM_THREADS).
void setThreadBudget(int threads);

/// Whether the calling thread is inside an OpenMP parallel region (which no exception may
/// leave).
bool inParallelRegion();

/// The budget `threads` (0: leave it) until the end of the scope, then the one before.
class ThreadBudget {
  public:
    explicit ThreadBudget(int threads);
    ~ThreadBudget();
    ThreadBudget(const ThreadBudget&) = delete;
    ThreadBudget& operator=(const ThreadBudget&) = delete;

  private:
    int previous_;
};

}  // namespace bde
