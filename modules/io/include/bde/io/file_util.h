// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// File reads: a regular file memory-mapped, standard input or a pipe read into memory.
// Writing is in atomic_output.h.

#include <cstddef>
#include <cstdint>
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
    /// Whether the bytes are a mapping of the file (else a copy in memory).
    bool mapped() const { return map_ != nullptr; }
    /// Drops the mapped pages wholly before `offset` from the process's memory (they are
    /// read from the file again if touched): a streamed reader's pages behind it. Nothing
    /// for bytes held in memory.
    void release(std::size_t offset) const;

  private:
    const void* map_ = nullptr;
    std::size_t size_ = 0;
    std::string owned_;
};

/// How a file's pages are brought in: all at once (a reader that parses the whole file), or
/// as they are touched, in order (a streamed reader, which releases them behind it).
enum class FileAccess { Whole, Sequential };

/// Reads a whole file, or standard input for "-". Throws InputError naming the path when it
/// cannot be opened or read. Sequential access copies standard input, a FIFO or a process
/// substitution to an unlinked temporary file (in TMPDIR, else /tmp) and maps that, so
/// that it streams as a file does; without a temporary file, or for Whole access, they are
/// read into memory.
///
/// Such an input has no size to check beforehand (`bde-info /dev/zero` never ends), so its
/// copy stops at a limit with an InputError naming it: BDE_MAX_INPUT when set (bytes, or
/// with a K, M, G or T suffix of 1024s), else for a temporary file half its filesystem's
/// free space, for memory half the physical memory. A file size limit
/// (ulimit -f, which ends a process by SIGXFSZ) is reported the same way.
FileBytes readFileOrStdin(const std::string& path, FileAccess access = FileAccess::Whole);

/// The limit above for a copy into the folder `dir` (empty: into memory); UsageError for a
/// BDE_MAX_INPUT that is not a size.
std::uint64_t inputCopyLimit(const std::string& dir);

}  // namespace bde::io
