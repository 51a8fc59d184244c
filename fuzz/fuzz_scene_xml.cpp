// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The scene XML reader on any bytes (files it names are looked up under /nonexistent).
#include "bde/io/scene_xml.h"

#include "fuzz_target.h"

BDE_FUZZ_TARGET(bde::io::readSceneFromMemory(bytes, "/nonexistent/scene.xml"))
