// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// A surfel tree file (bde-kdbuild) on any bytes: decoded with every check of its claims.
#include "bde/kdtree/tree_file.h"

#include "fuzz_target.h"

BDE_FUZZ_TARGET({
    bde::kdtree::TreeFileInfo info;
    bde::kdtree::decodeSurfelTree(bytes, "fuzz.kdt", info);
})
