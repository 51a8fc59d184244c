// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "leaf_records.h"

#include <algorithm>

#include "bde/core/check.h"
#include "bde/core/error.h"
#include "bde/core/huge_pages.h"

namespace bde::kdtree::detail {

std::vector<float> packRecords(const std::vector<std::uint32_t>& indices,
                               const SurfelView& surfels) {
    if (surfels.shape == SurfelShape::Disc && surfels.count > 0 && !surfels.normals)
        throw UsageError("disc surfels need normals");
    constexpr std::size_t R = kRecordFloats;
    std::vector<float> records;
    reserveHugePages(records, R * indices.size());
    records.resize(R * indices.size());
    bool inRange = true;
    for (std::size_t k = 0; k < indices.size(); ++k) {
        const std::uint32_t s = indices[k];
        if (s >= surfels.count) {
            inRange = false;
            continue;
        }
        float* rec = records.data() + R * k;
        std::copy_n(surfels.centers + 3 * std::size_t(s), 3, rec);
        const float r = surfels.radius(s);
        rec[3] = r * r;
        if (surfels.normals) std::copy_n(surfels.normals + 3 * std::size_t(s), 3, rec + 4);
        std::memcpy(rec + 7, &s, 4);
    }
    BDE_CHECK(inRange);
    return records;
}

}  // namespace bde::kdtree::detail
