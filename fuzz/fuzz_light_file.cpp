// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The light file reader (l_path) on any bytes.
#include "bde/io/scene_xml.h"

#include "fuzz_target.h"

BDE_FUZZ_TARGET(bde::io::readLightsFromMemory(bytes, "lights.txt"))
