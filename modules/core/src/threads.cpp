// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/core/threads.h"

#include <omp.h>

namespace bde {

int threadBudget() { return omp_get_max_threads(); }

bool inParallelRegion() { return omp_in_parallel() != 0; }

void setThreadBudget(int threads) {
    if (threads > 0) omp_set_num_threads(threads);
}

ThreadBudget::ThreadBudget(int threads) : previous_(omp_get_max_threads()) {
    setThreadBudget(threads);
}

ThreadBudget::~ThreadBudget() { omp_set_num_threads(previous_); }

}  // namespace bde
