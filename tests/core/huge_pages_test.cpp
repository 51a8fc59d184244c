// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Huge-page advice is a hint: it never changes what an array holds or how it grows, for
// any size (under a page, one huge page, many) and for null.
#include "bde/core/huge_pages.h"

#include <cstdint>
#include <numeric>

#include <gtest/gtest.h>

namespace bde {
namespace {

TEST(HugePages, AdviceNeverChangesWhatAVectorHolds) {
    for (std::size_t n :
         {std::size_t(0), std::size_t(10), std::size_t(1) << 19, (std::size_t(1) << 22) + 3}) {
        std::vector<std::uint32_t> v;
        reserveHugePages(v, n);
        EXPECT_GE(v.capacity(), n);
        const std::uint32_t* before = v.data();
        v.resize(n);
        std::iota(v.begin(), v.end(), 0u);
        EXPECT_EQ(v.data(), before) << "the reservation holds the elements";
        for (std::size_t i = 0; i < n; i += 4099) ASSERT_EQ(v[i], i);
    }
}

TEST(HugePages, AdvisingNothingOrAFragmentIsHarmless) {
    adviseHugePages(nullptr, 0);
    adviseHugePages(nullptr, std::size_t(1) << 30);
    int x = 3;
    adviseHugePages(&x, sizeof x);
    EXPECT_EQ(x, 3);
}

}  // namespace
}  // namespace bde
