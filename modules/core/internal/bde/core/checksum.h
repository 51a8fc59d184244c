// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The one checksum BDE writes into files and fingerprints: 64-bit FNV-1a (Fowler, Noll,
// Vo), byte by byte. Not cryptographic: it tells a changed or truncated file, or another
// scene, from the one expected.

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace bde {

/// FNV-1a's starting value (its 64-bit offset basis).
inline constexpr std::uint64_t kFnv1aStart = 14695981039346656037ull;

/// The checksum of `size` bytes at `data`, continuing from `h` (kFnv1aStart for a new
/// one): checksumming A then B with the first's result equals checksumming A and B.
inline std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t h = kFnv1aStart) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) {
        h ^= p[i];
        h *= 1099511628211ull;  // FNV's 64-bit prime
    }
    return h;
}

/// FNV-1a's step over 8-byte words instead of bytes (the tail byte by byte): about eight
/// times as fast, for fingerprints of large arrays (a render's clouds). A change within one
/// word always changes it (each step is a bijection of h). Not the value fnv1a gives.
inline std::uint64_t fnv1aWords(const void* data, std::size_t size, std::uint64_t h = kFnv1aStart) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= size; i += 8) {
        std::uint64_t word;
        std::memcpy(&word, p + i, 8);
        h ^= word;
        h *= 1099511628211ull;
    }
    return fnv1a(p + i, size - i, h);
}

}  // namespace bde
