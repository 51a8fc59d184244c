// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#include "bde/io/atomic_output.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <optional>

#include "bde/core/error.h"

namespace bde::io {

namespace {

// Temporary files the signal handler must remove: fixed storage, so that the handler
// only reads memory and calls unlink(), which is async-signal-safe.
constexpr int kSignalSlots = 8;
constexpr std::size_t kMaxTempPath = 4096;
char gTempPaths[kSignalSlots][kMaxTempPath];
std::atomic<bool> gSlotUsed[kSignalSlots];

// Temporary folders the handler must remove with their files, in the same way.
char gTempFolders[kSignalSlots][kMaxTempPath];
std::atomic<bool> gFolderUsed[kSignalSlots];

// Every catchable signal whose default action ends the process.
constexpr int kEndingSignals[] = {SIGINT,  SIGTERM, SIGHUP,  SIGQUIT, SIGUSR1,
                                  SIGUSR2, SIGALRM, SIGPIPE, SIGXFSZ};

// Symlink hops followed before giving up, as the kernel's own limit (MAXSYMLINKS).
constexpr int kMaxSymlinkHops = 40;

// Claims a slot of `used` for `path` in `paths`; -1 when every slot is taken (more than
// kSignalSlots open outputs: this one is not cleaned on a signal) or the path too long.
int registerPath(const std::string& path, char (&paths)[kSignalSlots][kMaxTempPath],
                 std::atomic<bool> (&used)[kSignalSlots]) {
    if (path.size() >= kMaxTempPath) return -1;
    for (int k = 0; k < kSignalSlots; ++k) {
        bool expected = false;
        if (used[k].load() || !used[k].compare_exchange_strong(expected, true)) continue;
        // Claimed, but the handler only trusts the path once it is complete.
        used[k].store(false);
        std::memcpy(paths[k], path.c_str(), path.size() + 1);
        used[k].store(true);
        return k;
    }
    return -1;
}

int registerTempFile(const std::string& path) { return registerPath(path, gTempPaths, gSlotUsed); }

void unregisterTempFile(int slot) {
    if (slot >= 0) gSlotUsed[slot].store(false);
}

// Removes the files of a flat folder, then the folder, with system calls alone
// (async-signal-safe: no allocation, no readdir).
void removeFlatFolder(const char* path) {
    const int dir = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dir >= 0) {
        alignas(8) char entries[4096];
        for (;;) {
            const long got = ::syscall(SYS_getdents64, dir, entries, sizeof entries);
            if (got <= 0) break;
            for (long at = 0; at < got;) {
                // struct linux_dirent64: inode (8), offset (8), record length (2), type (1), name.
                unsigned short length;
                std::memcpy(&length, entries + at + 16, sizeof length);
                const char* name = entries + at + 19;
                if (std::strcmp(name, ".") != 0 && std::strcmp(name, "..") != 0)
                    ::unlinkat(dir, name, 0);
                at += length;
            }
        }
        ::close(dir);
    }
    ::rmdir(path);
}

extern "C" void removeTempFilesAndReraise(int sig) {
    removeOpenTemporaryFiles();
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

std::string systemError() { return std::strerror(errno); }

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

std::string folderOf(const std::string& path) {
    std::string::size_type slash = path.rfind('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// The descriptor a path names by number (/dev/stdout, /dev/fd/3, /proc/self/fd/3), if any.
// These are the kernel's magic links: reopening or replacing them is never what was meant.
std::optional<int> descriptorNamedBy(const std::string& path) {
    if (path == "/dev/stdout") return STDOUT_FILENO;
    if (path == "/dev/stderr") return STDERR_FILENO;
    for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"}) {
        const std::size_t n = std::strlen(prefix);
        if (path.compare(0, n, prefix) != 0 || path.size() == n) continue;
        int fd = 0;
        for (std::size_t k = n; k < path.size(); ++k) {
            if (path[k] < '0' || path[k] > '9' || fd > 100000) return std::nullopt;
            fd = fd * 10 + (path[k] - '0');
        }
        return fd;
    }
    return std::nullopt;
}

// What an output path finally names once symlinks are followed.
struct ResolvedOutput {
    std::string path;       // the final target (may not exist yet)
    std::optional<int> fd;  // a descriptor named by number
    std::optional<struct stat> existing;
};

ResolvedOutput resolveOutput(const std::string& userPath) {
    ResolvedOutput out{userPath, descriptorNamedBy(userPath), std::nullopt};
    for (int hop = 0; !out.fd; ++hop) {
        struct stat st;
        if (::lstat(out.path.c_str(), &st) != 0) {
            if (errno == ENOENT) return out;  // a new file (or a dangling link's target)
            throw UsageError(userPath + ": cannot open output: " + systemError());
        }
        if (!S_ISLNK(st.st_mode)) {
            out.existing = st;
            return out;
        }
        if (hop == kMaxSymlinkHops)
            throw UsageError(userPath + ": cannot open output: too many levels of symbolic links");
        std::string link(static_cast<std::size_t>(st.st_size) + 256, '\0');
        ssize_t n = ::readlink(out.path.c_str(), link.data(), link.size());
        if (n < 0) throw UsageError(userPath + ": cannot read symbolic link: " + systemError());
        link.resize(static_cast<std::size_t>(n));
        out.path = link.front() == '/' ? link : folderOf(out.path) + link;
        out.fd = descriptorNamedBy(out.path);
    }
    return out;
}

}  // namespace

AtomicOutput::AtomicOutput(const std::string& path) : path_(path) {
    if (path == "-") {
        fd_ = STDOUT_FILENO;
        closeFd_ = false;
        return;
    }
    const ResolvedOutput where = resolveOutput(path);
    target_ = where.path;
    if (where.fd) {
        // Write to the descriptor itself: a dup keeps its offset and append mode.
        fd_ = ::fcntl(*where.fd, F_DUPFD_CLOEXEC, 3);
        if (fd_ < 0) throw UsageError(path + ": cannot open output: " + systemError());
        return;
    }
    if (where.existing && S_ISDIR(where.existing->st_mode))
        throw UsageError(path + ": is a directory, expected a file name");
    if (where.existing && !S_ISREG(where.existing->st_mode)) {
        // A device, FIFO or socket: write through, never rename over the node.
        fd_ = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
        if (fd_ < 0) throw UsageError(path + ": cannot open output: " + systemError());
        return;
    }
    if (where.existing && where.existing->st_nlink > 1)
        throw UsageError(path + ": has " + std::to_string(where.existing->st_nlink) +
                         " hard links; replacing it would leave the other names with the old "
                         "contents: remove it first or write to another name");

    // The temporary file lives beside the target so that rename() is atomic (same
    // file system) and a crash leaves at most a hidden ".name.XXXXXX" behind.
    const std::string folder = folderOf(target_);
    const std::string base = target_.substr(folder.size());
    if (base.empty()) throw UsageError(path + ": expected a file name, not a directory");
    temp_ = folder + "." + base + ".XXXXXX";
    fd_ = ::mkstemp(temp_.data());
    if (fd_ < 0) throw UsageError(path + ": cannot create output file: " + systemError());
    signalSlot_ = registerTempFile(temp_);
    if (where.existing) {
        // Keep the replaced file's owner where permitted (chown first: it clears set-id
        // bits), then its mode.
        const struct stat& old = *where.existing;
        if (::fchown(fd_, old.st_uid, old.st_gid) != 0) (void)!::fchown(fd_, -1, old.st_gid);
        ::fchmod(fd_, old.st_mode & 07777);
    } else {
        // mkstemp creates 0600; give the file the permissions a plain open() would.
        mode_t mask = ::umask(0);
        ::umask(mask);
        ::fchmod(fd_, 0666 & ~mask);
    }
}

void checkOutputPath(const std::string& path) {
    if (path == "-") return;
    struct stat st;
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) return;
    // The temporary file beside the target is made and removed again: every check the real
    // output makes, and the path left as it was.
    const AtomicOutput probe(path);
}

void AtomicOutput::write(std::string_view bytes) {
    if (!writeAll(fd_, bytes))
        throw InternalError((path_ == "-" ? std::string("<stdout>") : path_) +
                            ": cannot write: " + systemError());
    size_ += bytes.size();
}

void AtomicOutput::rewind() {
    if (size_ == 0) return;
    if (writesThrough()) throw InternalError(path_ + ": output written through cannot rewind");
    if (::ftruncate(fd_, 0) != 0 || ::lseek(fd_, 0, SEEK_SET) != 0)
        throw InternalError(path_ + ": cannot rewrite output: " + systemError());
    size_ = 0;
}

namespace {

// Copies `count` bytes at `from` to `to` in fd, in blocks, from the end when moving
// forward so that nothing is overwritten before it is read.
bool moveBytes(int fd, std::size_t from, std::size_t to, std::size_t count) {
    std::string block(std::size_t(1) << 20, '\0');
    for (std::size_t done = 0; done < count;) {
        const std::size_t n = std::min(block.size(), count - done);
        const std::size_t at = to > from ? count - done - n : done;
        if (::pread(fd, block.data(), n, off_t(from + at)) != ssize_t(n) ||
            ::pwrite(fd, block.data(), n, off_t(to + at)) != ssize_t(n))
            return false;
        done += n;
    }
    return true;
}

}  // namespace

void AtomicOutput::replaceStart(std::size_t oldSize, std::string_view start) {
    if (writesThrough()) throw InternalError(path_ + ": output written through cannot be patched");
    const std::size_t rest = size_ - oldSize;
    bool ok = moveBytes(fd_, oldSize, start.size(), rest) &&
              ::pwrite(fd_, start.data(), start.size(), 0) == ssize_t(start.size());
    if (ok && start.size() < oldSize) ok = ::ftruncate(fd_, off_t(start.size() + rest)) == 0;
    ok = ok && ::lseek(fd_, 0, SEEK_END) >= 0;
    if (!ok) throw InternalError(path_ + ": cannot write output file: " + systemError());
    size_ = start.size() + rest;
}

void AtomicOutput::commit() {
    committed_ = true;
    if (!closeFd_) return;
    const int fd = fd_;
    fd_ = -1;
    bool ok = ::close(fd) == 0;
    if (!temp_.empty()) {
        ok = ok && ::rename(temp_.c_str(), target_.c_str()) == 0;
        const int savedErrno = errno;
        if (!ok) ::unlink(temp_.c_str());
        unregisterTempFile(signalSlot_);
        signalSlot_ = -1;
        errno = savedErrno;
    }
    if (!ok) throw InternalError(path_ + ": cannot write output file: " + systemError());
}

AtomicOutput::~AtomicOutput() {
    if (committed_) return;
    if (closeFd_ && fd_ >= 0) ::close(fd_);
    if (!temp_.empty()) {
        ::unlink(temp_.c_str());
        unregisterTempFile(signalSlot_);
    }
}

void removeOpenTemporaryFiles() {
    for (int k = 0; k < kSignalSlots; ++k)
        if (gSlotUsed[k].load()) ::unlink(gTempPaths[k]);
    for (int k = 0; k < kSignalSlots; ++k)
        if (gFolderUsed[k].load()) removeFlatFolder(gTempFolders[k]);
}

TemporaryFolder::TemporaryFolder(const std::string& prefix) {
    std::string name = prefix + "XXXXXX";
    if (!::mkdtemp(name.data()))
        throw UsageError(name.substr(0, name.rfind('/') + 1) +
                         ": cannot create a folder: " + systemError());
    path_ = name;
    signalSlot_ = registerPath(path_, gTempFolders, gFolderUsed);
}

TemporaryFolder::~TemporaryFolder() {
    if (signalSlot_ >= 0) gFolderUsed[signalSlot_].store(false);
    removeFlatFolder(path_.c_str());
}

void removeTemporaryFilesOnSignal() {
    static const bool atExit = std::atexit([] { removeOpenTemporaryFiles(); }) == 0;
    (void)atExit;
    struct sigaction action {};
    action.sa_handler = removeTempFilesAndReraise;
    sigemptyset(&action.sa_mask);
    for (int sig : kEndingSignals) {
        struct sigaction previous {};
        if (::sigaction(sig, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN) continue;
        ::sigaction(sig, &action, nullptr);
    }
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
    AtomicOutput out(path);
    out.write(bytes);
    out.commit();
}

}  // namespace bde::io
