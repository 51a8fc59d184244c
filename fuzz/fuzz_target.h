// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What every fuzz target asserts: a parser given any bytes either returns or throws
// InputError with a one-line message; any other exception, a crash or a sanitizer report
// is a finding. BDE_FUZZ_TARGET(body) defines LLVMFuzzerTestOneInput around `body`, which
// sees the input as `bytes` (a std::string_view).

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "bde/core/error.h"

#define BDE_FUZZ_TARGET(body)                                                                \
    extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {      \
        const std::string_view bytes(reinterpret_cast<const char*>(data), size);             \
        try {                                                                                \
            body;                                                                            \
        } catch (const bde::InputError& e) {                                                 \
            if (std::string_view(e.what()).find('\n') != std::string_view::npos) {           \
                std::fprintf(stderr, "error message of more than one line: %s\n", e.what()); \
                std::abort();                                                                \
            }                                                                                \
        }                                                                                    \
        return 0;                                                                            \
    }
