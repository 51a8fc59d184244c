// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// A point tree file (bde-kdbuild --points) on any bytes.
#include "bde/kdtree/tree_file.h"

#include "fuzz_target.h"

BDE_FUZZ_TARGET({
    bde::kdtree::PointTreeFileInfo info;
    bde::kdtree::decodePointTree(bytes, "fuzz.kdp", info);
})
