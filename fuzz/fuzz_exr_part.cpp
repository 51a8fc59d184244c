// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde-render --merge's checks of a render part (tools/bde-render/parts.cpp) on any bytes
// taken as one part's .exr: OpenEXR's header, the placement and coverage checks, the
// attributes, the channels and their values, then the merge (and denoising) of what
// passes them.
#include <sys/mman.h>
#include <unistd.h>

#include <string>
#include <string_view>

#include "fuzz_target.h"
#include "parts.h"

namespace {

// The merge of the one part `bytes`, given to it as a file (a memfd: nothing on disk).
void mergeOnePart(std::string_view bytes) {
    const int fd = ::memfd_create("part.exr", 0);
    if (fd < 0) return;
    const bool written =
        ::write(fd, bytes.data(), bytes.size()) == static_cast<ssize_t>(bytes.size());
    try {
        if (written) bde::tool::mergeParts({"/proc/self/fd/" + std::to_string(fd)});
    } catch (...) {
        ::close(fd);
        throw;
    }
    ::close(fd);
}

}  // namespace

BDE_FUZZ_TARGET(mergeOnePart(bytes))
