// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A framed camera's lens as <camera> attributes: the fields of view and the lens shift
// (docs/scene-xml.md), for the tools that write or suggest a camera.

#include <cstdio>
#include <string>

#include "bde/core/scene.h"

namespace bde::tool {

/// `angle_x="..." angle_y="..."` (each that is set; angle_y="40", the default, if neither)
/// and `shift_x="..." shift_y="..."` when the lens is shifted.
inline std::string lensAttributes(const CameraDesc& c) {
    char text[64];
    std::string out;
    const auto add = [&](const char* name, float value) {
        std::snprintf(text, sizeof text, "%s=\"%.6g\"", name, value);
        out += (out.empty() ? "" : " ") + std::string(text);
    };
    if (c.angleX) add("angle_x", *c.angleX);
    if (c.angleY || !c.angleX) add("angle_y", c.angleY.value_or(40.0f));
    if (!c.shift.isZero(0)) {
        add("shift_x", c.shift.x());
        add("shift_y", c.shift.y());
    }
    return out;
}

}  // namespace bde::tool
