// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The surfel BVH on any surfels against brute force (surfel_bvh_check.h); a disagreement
// aborts, so libFuzzer keeps the input.
#include <cstdlib>

#include "fuzz_target.h"
#include "surfel_bvh_check.h"

BDE_FUZZ_TARGET({
    if (!bde::fuzz::bvhAgreesWithBruteForce(bytes)) std::abort();
})
