// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The PCD reader on any bytes: its header and ASCII body are BDE's own; binary bodies are
// checked against the header here before PCL decodes them.
#include "bde/io/cloud_io.h"

#include "fuzz_target.h"

BDE_FUZZ_TARGET(bde::io::readCloudFromMemory(bytes, "fuzz.pcd", {bde::io::Format::Pcd, false}))
