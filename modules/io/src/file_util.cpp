// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/io/file_util.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

#include "bde/core/error.h"

namespace bde::io {

namespace {

std::string systemError() { return std::strerror(errno); }

// Reads everything from fd into out; false on a read error.
bool readAll(int fd, std::string& out) {
    constexpr std::size_t kChunk = 1 << 20;
    for (;;) {
        std::size_t used = out.size();
        out.resize(used + kChunk);
        ssize_t got = ::read(fd, out.data() + used, kChunk);
        if (got < 0) {
            if (errno == EINTR) {
                out.resize(used);
                continue;
            }
            out.resize(used);
            return false;
        }
        out.resize(used + static_cast<std::size_t>(got));
        if (got == 0) return true;
    }
}

}  // namespace

FileBytes::FileBytes(FileBytes&& other) noexcept
    : map_(other.map_), size_(other.size_), owned_(std::move(other.owned_)) {
    other.map_ = nullptr;
    other.size_ = 0;
}

FileBytes& FileBytes::operator=(FileBytes&& other) noexcept {
    std::swap(map_, other.map_);
    std::swap(size_, other.size_);
    std::swap(owned_, other.owned_);
    return *this;
}

FileBytes::~FileBytes() {
    if (map_) ::munmap(const_cast<void*>(map_), size_);
}

void FileBytes::release(std::size_t offset) const {
    if (!map_) return;
    const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
    const std::size_t whole = std::min(offset, size_) / page * page;
    if (whole > 0) ::madvise(const_cast<void*>(map_), whole, MADV_DONTNEED);
}

FileBytes readFileOrStdin(const std::string& path, FileAccess access) {
    std::string bytes;
    if (path == "-") {
        if (!readAll(STDIN_FILENO, bytes))
            throw InputError(inFile("<stdin>"), "cannot read: " + systemError());
        return FileBytes(std::move(bytes));
    }
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw InputError(inFile(path), "cannot open: " + systemError());
    struct stat st;
    if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
        ::close(fd);
        throw InputError(inFile(path), "is a directory, expected a file");
    }
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
        // A regular file is mapped, not copied: the readers parse straight from the page
        // cache. MAP_POPULATE reads it in one go instead of one page fault per 4 KiB; a
        // streamed read asks for read-ahead instead, and keeps only the pages it is at.
        const bool whole = access == FileAccess::Whole;
        void* map = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ,
                           MAP_PRIVATE | (whole ? MAP_POPULATE : 0), fd, 0);
        if (map != MAP_FAILED) {
            if (!whole) ::madvise(map, static_cast<std::size_t>(st.st_size), MADV_SEQUENTIAL);
            ::close(fd);
            return FileBytes(map, static_cast<std::size_t>(st.st_size));
        }
    }
    bool ok = readAll(fd, bytes);
    int savedErrno = errno;
    ::close(fd);
    if (!ok) {
        errno = savedErrno;
        throw InputError(inFile(path), "cannot read: " + systemError());
    }
    return FileBytes(std::move(bytes));
}

}  // namespace bde::io
