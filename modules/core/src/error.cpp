// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/core/error.h"

#include "bde/core/check.h"

namespace bde {

std::string formatLocation(const ErrorLocation& where) {
    std::string out = where.file;
    auto add = [&out](const std::string& part) {
        if (!out.empty()) out += ": ";
        out += part;
    };
    if (where.line >= 0) add("line " + std::to_string(where.line));
    if (where.offset >= 0) add("byte " + std::to_string(where.offset));
    if (!where.field.empty()) add(where.field);
    return out;
}

InputError::InputError(const ErrorLocation& where, const std::string& what)
    : Error(formatLocation(where).empty() ? what : formatLocation(where) + ": " + what),
      where_(where) {}

namespace detail {
void checkFailed(const char* expr, const char* file, int line) {
    throw InternalError(std::string("internal check failed: ") + expr + " at " + file + ":" +
                        std::to_string(line));
}
}  // namespace detail

}  // namespace bde
