// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Large arrays backed by 2 MB pages where the kernel allows it. On Linux with
// transparent huge pages in "madvise" mode (Debian's default), each first touch of a
// 4 KB page of a fresh allocation is a page fault; on the virtual machines we measure,
// one costs 10-12 us, so filling a 64 MB array costs 0.16 s in faults alone. Advised
// memory faults in 2 MB at a time (docs/performance.md, "Page faults").

#include <cstddef>
#include <vector>

namespace bde {

/// Advises the kernel to back the whole 2 MB pages inside [data, data + bytes) with huge
/// pages. A hint: a no-op where unsupported or too small; never fails.
void adviseHugePages(const void* data, std::size_t bytes);

/// v.reserve(n), with the reserved storage advised for huge pages before it is touched.
template <typename T, typename A>
void reserveHugePages(std::vector<T, A>& v, std::size_t n) {
    v.reserve(n);
    adviseHugePages(v.data(), v.capacity() * sizeof(T));
}

}  // namespace bde
