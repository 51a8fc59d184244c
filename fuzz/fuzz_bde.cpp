// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The BDE ASCII reader (versions 1 and 2) on any bytes.
#include "bde/io/cloud_io.h"

#include "fuzz_target.h"

BDE_FUZZ_TARGET(bde::io::readCloudFromMemory(bytes, "fuzz.bde", {bde::io::Format::Bde, false}))
