// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What every bde-bench case reports: our time and the peer's, measured in the same run,
// as a table or as one JSON object per line:
//   {"bench": "...", "case": "...", "ours_s": ..., "peer": "...", "peer_s": ..., "ratio": ...}
// ratio = peer_s / ours_s, so above 1 means BDE is faster.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "bde/core/timing.h"

namespace bde::bench {

struct Result {
    std::string bench;   ///< "convert", "knn", ...
    std::string label;   ///< the case, e.g. "ply_ascii_to_pcd_binary"
    double oursSeconds;  ///< median over the repetitions
    std::string peer;    ///< "pcl", "flann", ...; empty: no peer measured
    double peerSeconds;
    std::string note;  ///< throughput or caveats, table only
    double ratio() const { return peerSeconds / oursSeconds; }
};

inline double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

using bde::secondsSince;  // every case times itself with the one clock (core/timing.h)

inline void printJson(const Result& r) {
    if (r.peer.empty()) {  // measured alone: no peer runs this case
        std::printf(
            "{\"bench\": \"%s\", \"case\": \"%s\", \"ours_s\": %.6f, \"peer\": null, "
            "\"peer_s\": null, \"ratio\": null}\n",
            r.bench.c_str(), r.label.c_str(), r.oursSeconds);
        return;
    }
    std::printf(
        "{\"bench\": \"%s\", \"case\": \"%s\", \"ours_s\": %.6f, \"peer\": \"%s\", "
        "\"peer_s\": %.6f, \"ratio\": %.3f}\n",
        r.bench.c_str(), r.label.c_str(), r.oursSeconds, r.peer.c_str(), r.peerSeconds, r.ratio());
}

inline void printTable(const std::vector<Result>& results) {
    std::printf("%-10s %-30s %10s %-8s %10s %7s  %s\n", "bench", "case", "ours [s]", "peer",
                "peer [s]", "ratio", "notes");
    for (const Result& r : results) {
        if (r.peer.empty()) {
            std::printf("%-10s %-30s %10.4f %-8s %10s %7s  %s\n", r.bench.c_str(), r.label.c_str(),
                        r.oursSeconds, "-", "-", "-", r.note.c_str());
            continue;
        }
        std::printf("%-10s %-30s %10.4f %-8s %10.4f %6.2fx  %s\n", r.bench.c_str(), r.label.c_str(),
                    r.oursSeconds, r.peer.c_str(), r.peerSeconds, r.ratio(), r.note.c_str());
    }
}

}  // namespace bde::bench
