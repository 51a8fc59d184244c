// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The X display check, alone in its file: Xlib's macros (Status, None, Bool) must not meet
// VTK's headers.
#include <cstdlib>
#include <string>

#include "bde/core/error.h"
#include "bde/view/viewer.h"

// clang-format off: Xlib after everything else (Eigen refuses to follow its macros)
#include <X11/Xlib.h>
// clang-format on

namespace bde::view {

void requireDisplay() {
    const char* name = std::getenv("DISPLAY");
    Display* display = XOpenDisplay(nullptr);
    if (!display)
        throw InputError(std::string("cannot open the X display") +
                         (name && *name ? std::string(" '") + name + "'"
                                        : std::string(" (DISPLAY is not set)")) +
                         ": bde-view draws through VTK and X; on a machine without one, run it "
                         "under xvfb-run -a");
    XCloseDisplay(display);
}

}  // namespace bde::view
