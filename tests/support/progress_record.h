// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a long operation reported to its Progress, and the contract every report keeps
// (bde/core/progress.h): on the calling thread, 0 first, rising, within [0, 1], 1 last,
// and coarse.

#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "bde/core/progress.h"

namespace bde::test {

struct ProgressRecord {
    std::vector<double> fractions;
    bool offThread = false;  // a report came from another thread than the caller's
};

/// A Progress that records into `record` (which must outlive it).
inline Progress recordInto(ProgressRecord& record) {
    const std::thread::id caller = std::this_thread::get_id();
    return [&record, caller](double f) {
        if (std::this_thread::get_id() != caller) record.offThread = true;
        record.fractions.push_back(f);
    };
}

/// Checks the contract; `what` names the operation in failures. At most `most` reports.
inline void expectProgressContract(const ProgressRecord& r, const std::string& what,
                                   std::size_t most = 600) {
    SCOPED_TRACE(what);
    ASSERT_FALSE(r.fractions.empty()) << "no progress reported";
    EXPECT_FALSE(r.offThread) << "reported from a worker thread";
    EXPECT_EQ(r.fractions.front(), 0.0) << "the first report is not 0";
    EXPECT_EQ(r.fractions.back(), 1.0) << "the last report is not 1";
    EXPECT_LE(r.fractions.size(), most) << "reports too fine-grained";
    for (std::size_t i = 0; i < r.fractions.size(); ++i) {
        EXPECT_GE(r.fractions[i], 0.0);
        EXPECT_LE(r.fractions[i], 1.0);
        if (i > 0) {
            EXPECT_GE(r.fractions[i], r.fractions[i - 1]) << "falls at report " << i;
        }
    }
}

/// True when some report lies strictly between 0 and 1 (the operation said how far it
/// was while it ran, not only that it started and ended).
inline bool reportsMidway(const ProgressRecord& r) {
    for (double f : r.fractions)
        if (f > 0.0 && f < 1.0) return true;
    return false;
}

}  // namespace bde::test
