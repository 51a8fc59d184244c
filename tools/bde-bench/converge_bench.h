// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// bde-bench render --converge: how soon a Monte Carlo picture is clean. The demo room
// (scenes/cornell_mc.xml with the bunny's normals, emitter sampling on) and a glossy
// variant (the bunny at specular 0.6, Phong 200), each rendered by every sampler
// configuration at growing paths per pixel; each row is the wall-clock time and the
// root-mean-square error against a long reference render (qmc + importance, another
// seed): of the linear radiance, of the display-referred image, and away from the lights.

#include <string>
#include <vector>

#include "bench_report.h"

namespace bde::bench {

struct ConvergeBenchOptions {
    std::string scenes, data;  ///< BDE's scenes/ and data/ folders
    int size = 160;            ///< image width and height (the demo's is 320)
    int referenceSamples = 1024;
    std::vector<int> samples = {4, 16, 64};
    int threads = 0;
};

std::vector<Result> runConvergeBench(const ConvergeBenchOptions& options);

}  // namespace bde::bench
