// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// ProgressMeter and progressPart: the fractions a long operation reports.
#include "bde/core/progress.h"

#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "progress_record.h"

namespace bde {
namespace {

using test::ProgressRecord;
using test::recordInto;

TEST(ProgressMeter, ReportsZeroThenCoarseStepsThenOne) {
    ProgressRecord r;
    {
        ProgressMeter meter(recordInto(r), 1000000);
        for (std::size_t i = 0; i < 1000000; ++i) meter.reached(i);
        meter.finish();
    }
    test::expectProgressContract(r, "a million items", 260);
    EXPECT_GE(r.fractions.size(), 250u);  // every 1/256, not only start and end
    EXPECT_TRUE(test::reportsMidway(r));
}

TEST(ProgressMeter, AnEmptyProgressCostsNothingAndSaysNothing) {
    ProgressMeter meter({}, 10);
    meter.reached(5);
    meter.add(5);
    meter.finish();  // no call to make: nothing to crash on
}

TEST(ProgressMeter, WorkersCountButOnlyTheOwnerReports) {
    ProgressRecord r;
    ProgressMeter meter(recordInto(r), 4000);
    std::thread worker([&] {
        for (int i = 0; i < 2000; ++i) meter.add(1);
    });
    worker.join();
    for (int i = 0; i < 2000; ++i) meter.add(1);
    meter.finish();
    test::expectProgressContract(r, "owner and worker");
    // The worker's half counted: the owner's first report after it is past a half.
    ASSERT_GE(r.fractions.size(), 2u);
    EXPECT_GT(r.fractions[1], 0.5);
}

TEST(ProgressPart, MapsAPhaseOntoItsShareOfTheWhole) {
    ProgressRecord r;
    const Progress whole = recordInto(r);
    progressPart(whole, 0.25, 0.75)(0.0);
    progressPart(whole, 0.25, 0.75)(0.5);
    progressPart(whole, 0.25, 0.75)(1.0);
    EXPECT_EQ(r.fractions, (std::vector<double>{0.25, 0.5, 0.75}));
    EXPECT_FALSE(progressPart({}, 0, 1));  // nothing to report to: empty
}

TEST(ProgressMeter, ATotalOfZeroStillStartsAndEnds) {
    ProgressRecord r;
    ProgressMeter meter(recordInto(r), 0);
    meter.finish();
    test::expectProgressContract(r, "no items");
}

}  // namespace
}  // namespace bde
