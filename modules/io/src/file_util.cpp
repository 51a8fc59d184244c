// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/io/file_util.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "bde/core/error.h"

namespace bde::io {

namespace {

std::string systemError() { return std::strerror(errno); }

InputError tooLarge(const std::string& name, std::uint64_t limit, const std::string& where) {
    return InputError(inFile(name), "more than " + std::to_string(limit) +
                                        " bytes, the most BDE copies of an input without a "
                                        "size into " +
                                        where + " (set BDE_MAX_INPUT, or TMPDIR to a larger disk)");
}

// "123", "64K", "2G": bytes, the suffixes powers of 1024; nullopt for anything else.
std::optional<std::uint64_t> parseSize(const std::string& text) {
    std::size_t used = 0;
    unsigned long long v = 0;
    try {
        v = std::stoull(text, &used);
    } catch (const std::exception&) {
        return std::nullopt;
    }
    if (text[0] == '-') return std::nullopt;
    const std::string unit = text.substr(used);
    const std::string units = "KMGT";
    if (unit.empty()) return v;
    if (unit.size() != 1 || units.find(unit[0]) == std::string::npos) return std::nullopt;
    const int shift = 10 * int(units.find(unit[0]) + 1);
    if (v > (std::numeric_limits<std::uint64_t>::max() >> shift)) return std::nullopt;
    return std::uint64_t(v) << shift;
}

// Reads everything from fd into out, at most `limit` bytes (InputError naming `name`
// beyond); false on a read error.
bool readAll(int fd, std::string& out, std::uint64_t limit, const std::string& name) {
    constexpr std::size_t kChunk = 1 << 20;
    for (;;) {
        if (out.size() > limit) throw tooLarge(name, limit, "memory");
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

// Writes all of `bytes` to fd; false on a write error.
bool writeAll(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t put = ::write(fd, bytes.data(), bytes.size());
        if (put < 0 && errno == EINTR) continue;
        if (put <= 0) return false;
        bytes.remove_prefix(std::size_t(put));
    }
    return true;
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

namespace {

// A pipe's bytes (standard input, a FIFO, a process substitution) copied from `from` to an
// unlinked temporary file (in TMPDIR, else /tmp) and mapped: a streamed read then holds
// the pages it is at, not the whole input. Null when no temporary file can be made (the
// input is then read into memory). `name` is for errors.
std::optional<FileBytes> spool(int from, const std::string& name) {
    const char* dir = std::getenv("TMPDIR");
    if (!dir || !*dir) dir = "/tmp";
    const int fd = ::open(dir, O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
    if (fd < 0) return std::nullopt;
    const std::uint64_t limit = inputCopyLimit(dir);
    // A file size limit fails the write (EFBIG) instead of ending the process by SIGXFSZ.
    struct sigaction ignore {
    }, before{};
    ignore.sa_handler = SIG_IGN;
    ::sigaction(SIGXFSZ, &ignore, &before);
    std::string block(std::size_t(1) << 20, '\0');
    std::uint64_t copied = 0;
    for (;;) {
        const ssize_t got = ::read(from, block.data(), block.size());
        if (got < 0 && errno == EINTR) continue;
        const bool ok = got >= 0 && writeAll(fd, std::string_view(block.data(), std::size_t(got)));
        copied += got > 0 ? std::uint64_t(got) : 0;
        if (!ok || copied > limit) {
            const std::string why = systemError();
            ::close(fd);
            ::sigaction(SIGXFSZ, &before, nullptr);
            if (ok) throw tooLarge(name, limit, "a temporary file in " + std::string(dir));
            throw InputError(inFile(name),
                             "cannot copy to a temporary file in " + std::string(dir) + ": " + why);
        }
        if (got == 0) break;
    }
    ::sigaction(SIGXFSZ, &before, nullptr);
    struct stat st;
    void* map = MAP_FAILED;
    if (::fstat(fd, &st) == 0 && st.st_size > 0)
        map = ::mmap(nullptr, std::size_t(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
    ::close(fd);  // the mapping keeps the file
    if (map == MAP_FAILED) return FileBytes(std::string());
    ::madvise(map, std::size_t(st.st_size), MADV_SEQUENTIAL);
    return FileBytes(map, std::size_t(st.st_size));
}

}  // namespace

std::uint64_t inputCopyLimit(const std::string& dir) {
    if (const char* given = std::getenv("BDE_MAX_INPUT"); given && *given) {
        const std::optional<std::uint64_t> size = parseSize(given);
        if (!size)
            throw UsageError(std::string("BDE_MAX_INPUT=") + given +
                             ": expected a size in bytes, with K, M, G or T for 1024s");
        return *size;
    }
    if (dir.empty()) {
        const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
        return pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page) / 2
                                     : std::numeric_limits<std::uint64_t>::max();
    }
    struct statvfs fs;
    if (::statvfs(dir.c_str(), &fs) != 0) return std::numeric_limits<std::uint64_t>::max();
    const std::uint64_t free = std::uint64_t(fs.f_bavail) * std::uint64_t(fs.f_frsize);
    return free / 2;
}

FileBytes readFileOrStdin(const std::string& path, FileAccess access) {
    std::string bytes;
    const bool sequential = access == FileAccess::Sequential;
    if (path == "-" && sequential)
        if (std::optional<FileBytes> spooled = spool(STDIN_FILENO, "<stdin>"))
            return std::move(*spooled);
    if (path == "-") {
        if (!readAll(STDIN_FILENO, bytes, inputCopyLimit(""), "<stdin>"))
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
    if (sequential && ::fstat(fd, &st) == 0 && !S_ISREG(st.st_mode)) {  // a FIFO, say
        std::optional<FileBytes> spooled;
        try {
            spooled = spool(fd, path);
        } catch (...) {
            ::close(fd);
            throw;
        }
        if (spooled) {
            ::close(fd);
            return std::move(*spooled);
        }
    }
    // A regular file's size is known; a pipe's or device's copy is capped.
    const bool sized = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
    bool ok = false;
    try {
        ok = readAll(fd, bytes,
                     sized ? std::numeric_limits<std::uint64_t>::max() : inputCopyLimit(""), path);
    } catch (...) {
        ::close(fd);
        throw;
    }
    int savedErrno = errno;
    ::close(fd);
    if (!ok) {
        errno = savedErrno;
        throw InputError(inFile(path), "cannot read: " + systemError());
    }
    return FileBytes(std::move(bytes));
}

}  // namespace bde::io
