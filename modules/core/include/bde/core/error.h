// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The error types of BDE: every failure says where it happened (file, line or field) and
// what was expected. Tools map the three kinds to exit codes 1, 2 and 3.

#include <stdexcept>
#include <string>

namespace bde {

/// Where a problem was found. Empty members are left out of the message; line and byte
/// offsets are 1-based lines and 0-based bytes, -1 when unknown.
struct ErrorLocation {
    std::string file;   ///< path as the user gave it, "-" or "<stdin>" for standard input
    long line = -1;     ///< 1-based line of a text file
    long offset = -1;   ///< 0-based byte offset in a binary file
    std::string field;  ///< element, field or attribute name
};

/// A location that names only the file.
inline ErrorLocation inFile(const std::string& file) { return ErrorLocation{file, -1, -1, {}}; }

/// Base class of everything BDE throws. what() is one line, ready for stderr.
class Error : public std::runtime_error {
  public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// The input data is bad: a malformed, truncated or inconsistent file. Exit code 2.
class InputError : public Error {
  public:
    /// Message "<file>: line <n>: <field>: <what>"; missing parts are omitted. Always one
    /// line: control bytes become '?', and a message is cut after 1000 characters.
    InputError(const ErrorLocation& where, const std::string& what);
    explicit InputError(const std::string& message);
    const ErrorLocation& where() const { return where_; }

  private:
    ErrorLocation where_;
};

/// The caller asked for something impossible (bad option, unsupported combination).
/// Exit code 1.
class UsageError : public Error {
  public:
    explicit UsageError(const std::string& message) : Error(message) {}
};

/// A broken invariant inside BDE, or a failing system call. Exit code 3.
class InternalError : public Error {
  public:
    explicit InternalError(const std::string& message) : Error(message) {}
};

/// Formats a location as "file: line 3: field" (the prefix of InputError messages).
std::string formatLocation(const ErrorLocation& where);

}  // namespace bde
