// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Whole-file reads (or standard input) and atomic writes: a temporary file beside the
// target, renamed into place only once everything is written.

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

/// An output file that appears under its name only when commit() succeeds: the bytes go
/// to a temporary file beside it (same file system, so the final rename is atomic). If the
/// object is destroyed uncommitted (an exception, say), the temporary file is removed and
/// an existing file at `path` is left as it was. "-" writes straight to standard output.
class AtomicOutput {
  public:
    /// Throws UsageError when the temporary file cannot be created (missing folder, no
    /// permission).
    explicit AtomicOutput(const std::string& path);
    AtomicOutput(const AtomicOutput&) = delete;
    AtomicOutput& operator=(const AtomicOutput&) = delete;
    ~AtomicOutput();

    /// Appends bytes; throws InternalError on a write error (disk full, say).
    void write(std::string_view bytes);
    /// Closes the file and renames it into place.
    void commit();

  private:
    std::string path_, temp_;
    int fd_ = -1;
    int signalSlot_ = -1;  // registration for removeTemporaryFilesOnSignal
    bool committed_ = false;
};

/// Installs handlers for SIGINT, SIGTERM and SIGHUP that remove the temporary files of
/// every AtomicOutput still open, then end the process by the same signal. The tools call
/// this first, so that Ctrl-C during a long write leaves nothing behind.
void removeTemporaryFilesOnSignal();

/// Writes `bytes` to `path` atomically, or to standard output for "-". On any failure the
/// temporary file is removed, an existing `path` is left as it was, and InputError (bad
/// path) or InternalError (disk full, say) is thrown.
void writeFileAtomically(const std::string& path, std::string_view bytes);

}  // namespace bde::io
