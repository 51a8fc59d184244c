// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The LAS reader (headers, variable length records, extra bytes, point formats 0-10) on
// any bytes.
#include "bde/io/cloud_io.h"

#include "fuzz_target.h"

BDE_FUZZ_TARGET(bde::io::readCloudFromMemory(bytes, "fuzz.las", {bde::io::Format::Las, false}))
