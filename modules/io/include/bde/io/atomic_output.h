// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Output that never destroys what it replaces. What the output path names decides how it
// is written:
//
//   "-"                         standard output
//   /dev/stdout, /dev/stderr,   written to that descriptor as it is (its offset, its append
//   /dev/fd/N, /proc/self/fd/N  mode), never reopened or replaced
//   nothing yet                 a temporary file beside it, renamed into place on commit;
//                               mode 0666 less the umask, as open() would give
//   a regular file              the same, and the new file takes the old one's mode and,
//                               where permitted, its owner and group
//   a regular file with other   refused (UsageError): a rename would leave the other names
//   hard links                  with the old contents, and an in-place write is not atomic
//   a symlink                   followed (chains too, dangling ones to the file they name);
//                               the temporary file goes beside the final target, and the
//                               link itself stays
//   a device, FIFO or socket    written through (opened for writing, never replaced): a
//                               failed write there cannot be undone, but the node survives
//   a directory                 refused (UsageError)

#include <string>
#include <string_view>

namespace bde::io {

/// An output file that appears under its name only when commit() succeeds (see the table at
/// the top of this header for paths that are not plain files). If the object is destroyed
/// uncommitted (an exception, say), the temporary file is removed and whatever was at the
/// path is left as it was.
class AtomicOutput {
  public:
    /// Throws UsageError when the output cannot be opened (missing folder, no permission, a
    /// directory, a file with other hard links).
    explicit AtomicOutput(const std::string& path);
    AtomicOutput(const AtomicOutput&) = delete;
    AtomicOutput& operator=(const AtomicOutput&) = delete;
    ~AtomicOutput();

    /// Appends bytes; throws InternalError on a write error (disk full, file size limit).
    void write(std::string_view bytes);
    /// Closes the file and renames it into place.
    void commit();

    /// True when the bytes go straight to their destination (standard output, a device, a
    /// FIFO): then nothing written can be taken back, and rewind and replaceStart refuse.
    bool writesThrough() const { return temp_.empty(); }
    /// Empties the temporary file, to write it again from the start (nothing to do, and
    /// allowed written through, while nothing is written).
    void rewind();
    /// Replaces the first `oldSize` bytes written with `start` (of any length), moving what
    /// follows: a header whose counts are known only at the end. Costs a copy of the rest
    /// when the lengths differ.
    void replaceStart(std::size_t oldSize, std::string_view start);

  private:
    std::string path_;      // as the user named it, for messages
    std::string target_;    // the file the rename replaces (symlinks followed)
    std::string temp_;      // empty when written through
    std::size_t size_ = 0;  // bytes written
    int fd_ = -1;
    bool closeFd_ = true;  // false for standard output itself
    int signalSlot_ = -1;  // registration for removeTemporaryFilesOnSignal
    bool committed_ = false;
};

/// Throws the UsageError that opening an AtomicOutput at `path` would (a missing folder,
/// no permission, a directory, a file with other hard links), changing nothing there: for
/// tools to refuse a bad output path before their work, not after it. Standard output,
/// devices, FIFOs and sockets are not opened (a FIFO would block for a reader).
void checkOutputPath(const std::string& path);

/// Installs handlers for every catchable signal whose default ends the process (INT, TERM,
/// HUP, QUIT, USR1, USR2, ALRM, PIPE, XFSZ) that remove the temporary files of every
/// AtomicOutput still open, then end the process by the same signal; and does the same
/// at exit() (a library ending the process: libgomp does when it cannot start a thread).
/// A signal the process was started with ignored (nohup's HUP, say) stays ignored. The
/// tools call this first.
void removeTemporaryFilesOnSignal();

/// Removes the temporary files of every AtomicOutput still open, and every
/// TemporaryFolder with the files in it (async-signal-safe), for handlers that end the
/// process another way.
void removeOpenTemporaryFiles();

/// A fresh folder (of files, no subfolders) named `prefix` + six random characters, which
/// removeTemporaryFilesOnSignal's handlers remove with its files, as they remove an
/// AtomicOutput's temporary file; removed with what is left in it when destroyed.
/// UsageError naming the folder it would be in when it cannot be made.
class TemporaryFolder {
  public:
    explicit TemporaryFolder(const std::string& prefix);
    ~TemporaryFolder();
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;
    const std::string& path() const { return path_; }

  private:
    std::string path_;
    int signalSlot_ = -1;
};

/// Writes `bytes` to `path` as AtomicOutput does. On any failure whatever was at `path` is
/// left as it was, and UsageError (bad path) or InternalError (disk full, say) is thrown.
void writeFileAtomically(const std::string& path, std::string_view bytes);

}  // namespace bde::io
