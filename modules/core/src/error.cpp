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

namespace {

// An error message is one line a terminal shows as it is: control bytes (a newline from a
// file's header, an escape sequence) become '?', and text quoted from a file is cut, so
// that a 100 MB token never becomes a 100 MB message.
std::string oneLine(std::string message) {
    constexpr std::size_t kMaxLength = 1000;
    if (message.size() > kMaxLength) message = message.substr(0, kMaxLength) + "...";
    for (char& c : message)
        if (static_cast<unsigned char>(c) < 32 || c == 127) c = '?';
    return message;
}

}  // namespace

InputError::InputError(const ErrorLocation& where, const std::string& what)
    : Error(oneLine(formatLocation(where).empty() ? what : formatLocation(where) + ": " + what)),
      where_(where) {}

InputError::InputError(const std::string& message) : Error(oneLine(message)) {}

namespace detail {
void checkFailed(const char* expr, const char* file, int line) {
    throw InternalError(std::string("internal check failed: ") + expr + " at " + file + ":" +
                        std::to_string(line));
}
}  // namespace detail

}  // namespace bde
