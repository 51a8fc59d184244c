// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The XYZ reader on any bytes.
#include "bde/io/cloud_io.h"

#include "fuzz_target.h"

BDE_FUZZ_TARGET(bde::io::readCloudFromMemory(bytes, "fuzz.xyz", {bde::io::Format::Xyz, false}))
