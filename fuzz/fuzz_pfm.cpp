// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// BDE's PFM reader (bde.read_image, the tests' reference images) on any bytes.
#include "bde/io/image_io.h"

#include "fuzz_target.h"

BDE_FUZZ_TARGET(bde::io::readPfmFromMemory(bytes, "image.pfm"))
