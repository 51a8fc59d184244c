// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The PLY reader (ASCII, both binary byte orders) on any bytes.
#include "bde/io/cloud_io.h"

#include "fuzz_target.h"

BDE_FUZZ_TARGET(bde::io::readCloudFromMemory(bytes, "fuzz.ply", {bde::io::Format::Ply, false}))
