// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Whole-file reads: a regular file memory-mapped, standard input or a pipe read into memory.
// Writing is in atomic_output.h.

#include <cstddef>
#include <string>
#include <string_view>

namespace bde::io {

/// The bytes of a whole file: memory-mapped for a regular file (no copy), read into memory
/// for standard input or a pipe. Move-only; the view lives as long as the object.
class FileBytes {
  public:
    FileBytes() = default;
    explicit FileBytes(std::string bytes) : owned_(std::move(bytes)) {}
    FileBytes(const void* map, std::size_t size) : map_(map), size_(size) {}
    FileBytes(FileBytes&& other) noexcept;
    FileBytes& operator=(FileBytes&& other) noexcept;
    FileBytes(const FileBytes&) = delete;
    FileBytes& operator=(const FileBytes&) = delete;
    ~FileBytes();

    std::string_view view() const {
        return map_ ? std::string_view(static_cast<const char*>(map_), size_) : owned_;
    }

  private:
    const void* map_ = nullptr;
    std::size_t size_ = 0;
    std::string owned_;
};

/// Reads a whole file, or standard input for "-". Throws InputError naming the path when it
/// cannot be opened or read.
FileBytes readFileOrStdin(const std::string& path);

}  // namespace bde::io
