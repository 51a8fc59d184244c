// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Whole-file reads (or standard input) and atomic writes: a temporary file beside the
// target, renamed into place only once everything is written.

#include <string>
#include <string_view>

namespace bde::io {

/// Reads a whole file, or standard input for "-". Throws InputError naming the path when it
/// cannot be opened or read.
std::string readFileOrStdin(const std::string& path);

/// Writes `bytes` to `path` atomically, or to standard output for "-". On any failure the
/// temporary file is removed, an existing `path` is left as it was, and InputError (bad
/// path) or InternalError (disk full, say) is thrown.
void writeFileAtomically(const std::string& path, std::string_view bytes);

}  // namespace bde::io
