// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// FNV-1a against its published test values, continued checksums, and the word-wise
// variant's promise: any change of the bytes, in a word or in the tail, changes it.
#include "bde/core/checksum.h"

#include <string>

#include <gtest/gtest.h>

namespace bde {
namespace {

TEST(Checksum, Fnv1aGivesThePublishedValues) {
    EXPECT_EQ(fnv1a("", 0), 0xcbf29ce484222325ull);  // the offset basis
    EXPECT_EQ(fnv1a("a", 1), 0xaf63dc4c8601ec8cull);
    EXPECT_EQ(fnv1a("foobar", 6), 0x85944171f73967e8ull);
}

TEST(Checksum, AChecksumContinuesFromAnother) {
    const std::string text = "the bytes of a tree file, in two parts";
    EXPECT_EQ(fnv1a(text.data() + 10, text.size() - 10, fnv1a(text.data(), 10)),
              fnv1a(text.data(), text.size()));
    // Words: continuing at a multiple of 8 gives the whole's value.
    EXPECT_EQ(fnv1aWords(text.data() + 16, text.size() - 16, fnv1aWords(text.data(), 16)),
              fnv1aWords(text.data(), text.size()));
}

TEST(Checksum, EveryChangedByteChangesTheWordChecksum) {
    std::string bytes(45, '\0');  // five words and a tail of five bytes
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = char(i * 37);
    const std::uint64_t original = fnv1aWords(bytes.data(), bytes.size());
    EXPECT_NE(original, fnv1a(bytes.data(), bytes.size()));
    for (std::size_t i = 0; i < bytes.size(); ++i)
        for (int bit = 0; bit < 8; ++bit) {
            std::string changed = bytes;
            changed[i] = char(changed[i] ^ (1 << bit));
            EXPECT_NE(fnv1aWords(changed.data(), changed.size()), original)
                << "byte " << i << " bit " << bit;
        }
}

}  // namespace
}  // namespace bde
