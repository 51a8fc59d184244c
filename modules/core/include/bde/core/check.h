// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Invariant checks for programmer errors (not for bad input, which throws InputError).
// BDE_CHECK is always on; BDE_DCHECK only in debug builds. Both throw InternalError so
// that tools still clean up and exit with code 3, where pbrt's CHECK aborts.

#include "bde/core/error.h"

namespace bde::detail {
[[noreturn]] void checkFailed(const char* expr, const char* file, int line);
}

#define BDE_CHECK(expr) \
    ((expr) ? static_cast<void>(0) : ::bde::detail::checkFailed(#expr, __FILE__, __LINE__))

#ifdef NDEBUG
#define BDE_DCHECK(expr) static_cast<void>(0)
#else
#define BDE_DCHECK(expr) BDE_CHECK(expr)
#endif
