// SPDX-License-Identifier: BSD-3-Clause
#include "bde/io/file_util.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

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

std::string readFileOrStdin(const std::string& path) {
    std::string bytes;
    if (path == "-") {
        if (!readAll(STDIN_FILENO, bytes))
            throw InputError(inFile("<stdin>"), "cannot read: " + systemError());
        return bytes;
    }
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw InputError(inFile(path), "cannot open: " + systemError());
    struct stat st;
    if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
        ::close(fd);
        throw InputError(inFile(path), "is a directory, expected a file");
    }
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) bytes.reserve(st.st_size);
    bool ok = readAll(fd, bytes);
    int savedErrno = errno;
    ::close(fd);
    if (!ok) {
        errno = savedErrno;
        throw InputError(inFile(path), "cannot read: " + systemError());
    }
    return bytes;
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
    if (path == "-") {
        if (!writeAll(STDOUT_FILENO, bytes))
            throw InternalError("<stdout>: cannot write: " + systemError());
        return;
    }
    // The temporary file lives beside the target so that rename() is atomic (same
    // file system) and a crash leaves at most a hidden ".name.XXXXXX" behind.
    std::string::size_type slash = path.rfind('/');
    std::string dir = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
    std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
    if (base.empty()) throw UsageError(path + ": expected a file name, not a directory");
    std::string temp = dir + "." + base + ".XXXXXX";
    int fd = ::mkstemp(temp.data());
    if (fd < 0) throw UsageError(path + ": cannot create output file: " + systemError());
    // mkstemp creates 0600; give the file the permissions a plain open() would.
    mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    bool ok = writeAll(fd, bytes);
    int savedErrno = errno;
    if (::close(fd) != 0 && ok) {
        ok = false;
        savedErrno = errno;
    }
    if (ok && ::rename(temp.c_str(), path.c_str()) != 0) {
        ok = false;
        savedErrno = errno;
    }
    if (!ok) {
        ::unlink(temp.c_str());
        errno = savedErrno;
        throw InternalError(path + ": cannot write output file: " + systemError());
    }
}

}  // namespace bde::io
