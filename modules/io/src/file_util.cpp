// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/io/file_util.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <utility>

#include "bde/core/error.h"

namespace bde::io {

namespace {

// Temporary files the signal handler must remove: fixed storage, so that the handler
// only reads memory and calls unlink(), which is async-signal-safe.
constexpr int kSignalSlots = 8;
constexpr std::size_t kMaxTempPath = 4096;
char gTempPaths[kSignalSlots][kMaxTempPath];
std::atomic<bool> gSlotUsed[kSignalSlots];

int registerTempFile(const std::string& path) {
    if (path.size() >= kMaxTempPath) return -1;
    for (int k = 0; k < kSignalSlots; ++k) {
        bool expected = false;
        if (gSlotUsed[k].load() || !gSlotUsed[k].compare_exchange_strong(expected, true)) continue;
        // Claimed, but the handler only trusts the path once it is complete.
        gSlotUsed[k].store(false);
        std::memcpy(gTempPaths[k], path.c_str(), path.size() + 1);
        gSlotUsed[k].store(true);
        return k;
    }
    return -1;  // more than kSignalSlots open outputs: this one is not cleaned on a signal
}

void unregisterTempFile(int slot) {
    if (slot >= 0) gSlotUsed[slot].store(false);
}

extern "C" void removeTempFilesAndReraise(int sig) {
    for (int k = 0; k < kSignalSlots; ++k)
        if (gSlotUsed[k].load()) ::unlink(gTempPaths[k]);
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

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

bool writeAll(int fd, std::string_view bytes) {
    while (!bytes.empty()) {
        ssize_t put = ::write(fd, bytes.data(), bytes.size());
        if (put < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        bytes.remove_prefix(static_cast<std::size_t>(put));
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

FileBytes readFileOrStdin(const std::string& path) {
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
        // cache. MAP_POPULATE reads it in one go instead of one page fault per 4 KiB.
        void* map = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ,
                           MAP_PRIVATE | MAP_POPULATE, fd, 0);
        if (map != MAP_FAILED) {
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

AtomicOutput::AtomicOutput(const std::string& path) : path_(path) {
    if (path == "-") {
        fd_ = STDOUT_FILENO;
        return;
    }
    // The temporary file lives beside the target so that rename() is atomic (same
    // file system) and a crash leaves at most a hidden ".name.XXXXXX" behind.
    std::string::size_type slash = path.rfind('/');
    std::string dir = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
    std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    if (base.empty()) throw UsageError(path + ": expected a file name, not a directory");
    temp_ = dir + "." + base + ".XXXXXX";
    fd_ = ::mkstemp(temp_.data());
    if (fd_ < 0) throw UsageError(path + ": cannot create output file: " + systemError());
    // mkstemp creates 0600; give the file the permissions a plain open() would.
    mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd_, 0666 & ~mask);
    signalSlot_ = registerTempFile(temp_);
}

void AtomicOutput::write(std::string_view bytes) {
    if (!writeAll(fd_, bytes))
        throw InternalError((path_ == "-" ? std::string("<stdout>") : path_) +
                            ": cannot write: " + systemError());
}

void AtomicOutput::commit() {
    if (path_ == "-") {
        committed_ = true;
        return;
    }
    int fd = fd_;
    fd_ = -1;
    const bool ok = ::close(fd) == 0 && ::rename(temp_.c_str(), path_.c_str()) == 0;
    unregisterTempFile(signalSlot_);
    signalSlot_ = -1;
    if (!ok) {
        int savedErrno = errno;
        ::unlink(temp_.c_str());
        errno = savedErrno;
        throw InternalError(path_ + ": cannot write output file: " + systemError());
    }
    committed_ = true;
}

AtomicOutput::~AtomicOutput() {
    if (path_ == "-" || committed_) return;
    if (fd_ >= 0) ::close(fd_);
    ::unlink(temp_.c_str());
    unregisterTempFile(signalSlot_);
}

void removeTemporaryFilesOnSignal() {
    struct sigaction action {};
    action.sa_handler = removeTempFilesAndReraise;
    sigemptyset(&action.sa_mask);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &action, nullptr);
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
    AtomicOutput out(path);
    out.write(bytes);
    out.commit();
}

}  // namespace bde::io
