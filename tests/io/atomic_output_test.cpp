// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Output never destroys what it replaces: symlinks are followed, devices and FIFOs written
// through, modes and owners kept, hard links refused, and no temporary file survives a
// failure or a signal. Everything happens in a temporary folder: nothing here touches /dev.
#include "bde/io/atomic_output.h"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <thread>

#include "bde/core/error.h"

#include "test_support.h"

namespace bde::io {
namespace {

struct stat statOf(const std::string& path, bool followLinks = true) {
    struct stat st {};
    EXPECT_EQ(followLinks ? ::stat(path.c_str(), &st) : ::lstat(path.c_str(), &st), 0) << path;
    return st;
}

std::string messageOf(const std::string& path) {
    try {
        writeFileAtomically(path, "new");
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(AtomicOutput, ReplacesARegularFileAndLeavesNoTemporary) {
    test::TempDir tmp;
    std::string path = tmp.file("out.pcd");
    test::writeText(path, "precious");
    EXPECT_THROW(writeFileAtomically(tmp.file("missing/dir/out.pcd"), "x"), UsageError);
    writeFileAtomically(path, "new contents");
    EXPECT_EQ(test::readText(path), "new contents");
    EXPECT_EQ(tmp.entries(), std::vector<std::string>{"out.pcd"});
}

TEST(AtomicOutput, UncommittedOutputLeavesTheOldFile) {
    test::TempDir tmp;
    std::string path = tmp.file("out.pcd");
    test::writeText(path, "precious");
    {
        AtomicOutput out(path);
        out.write("half");
    }  // destroyed without commit, as when an exception unwinds
    EXPECT_EQ(test::readText(path), "precious");
    EXPECT_EQ(tmp.entries(), std::vector<std::string>{"out.pcd"});
}

// checkOutputPath refuses what opening would, and changes nothing, whatever the path is.
TEST(AtomicOutput, CheckingAnOutputPathChangesNothingThere) {
    test::TempDir tmp;
    const std::string path = tmp.file("out.pcd");
    checkOutputPath(path);  // nothing there yet: nothing made
    EXPECT_EQ(tmp.entries(), std::vector<std::string>{});
    test::writeText(path, "precious");
    checkOutputPath(path);
    EXPECT_EQ(test::readText(path), "precious");
    EXPECT_THROW(checkOutputPath(tmp.file("missing/out.pcd")), UsageError);
    std::filesystem::create_directory(tmp.file("folder"));
    EXPECT_THROW(checkOutputPath(tmp.file("folder")), UsageError);
    // A FIFO is not opened (that would wait for a reader).
    ASSERT_EQ(::mkfifo(tmp.file("fifo").c_str(), 0600), 0);
    checkOutputPath(tmp.file("fifo"));
    checkOutputPath("-");
    EXPECT_EQ(tmp.entries(), (std::vector<std::string>{"fifo", "folder", "out.pcd"}));
}

TEST(AtomicOutput, FollowsASymlinkChainAndKeepsTheLinks) {
    test::TempDir tmp;
    ASSERT_EQ(::mkdir(tmp.file("real").c_str(), 0755), 0);
    test::writeText(tmp.file("real/target.ply"), "old");
    ASSERT_EQ(::symlink("real/target.ply", tmp.file("hop").c_str()), 0);  // relative
    ASSERT_EQ(::symlink(tmp.file("hop").c_str(), tmp.file("link.ply").c_str()), 0);
    writeFileAtomically(tmp.file("link.ply"), "new");
    EXPECT_TRUE(S_ISLNK(statOf(tmp.file("link.ply"), false).st_mode));
    EXPECT_TRUE(S_ISLNK(statOf(tmp.file("hop"), false).st_mode));
    EXPECT_EQ(test::readText(tmp.file("real/target.ply")), "new");
    // The temporary file went beside the target, and is gone.
    EXPECT_EQ(tmp.entries(), (std::vector<std::string>{"hop", "link.ply", "real"}));
    EXPECT_EQ(std::filesystem::directory_iterator(tmp.file("real"))->path().filename(),
              "target.ply");
}

TEST(AtomicOutput, ADanglingSymlinkCreatesItsTarget) {
    test::TempDir tmp;
    ASSERT_EQ(::symlink("made.bde", tmp.file("link.bde").c_str()), 0);
    writeFileAtomically(tmp.file("link.bde"), "new");
    EXPECT_TRUE(S_ISLNK(statOf(tmp.file("link.bde"), false).st_mode));
    EXPECT_EQ(test::readText(tmp.file("made.bde")), "new");
}

TEST(AtomicOutput, ASymlinkLoopIsAnError) {
    test::TempDir tmp;
    ASSERT_EQ(::symlink("b", tmp.file("a").c_str()), 0);
    ASSERT_EQ(::symlink("a", tmp.file("b").c_str()), 0);
    EXPECT_EQ(messageOf(tmp.file("a")),
              tmp.file("a") + ": cannot open output: too many levels of symbolic links");
}

TEST(AtomicOutput, AFifoIsWrittenThroughNotReplaced) {
    // A FIFO stands for every node that is not a regular file (devices such as /dev/null,
    // sockets): the test cannot make a device node without root, nor touch the real ones.
    test::TempDir tmp;
    const std::string fifo = tmp.file("pipe");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::string received;
    std::thread reader([&] { received = test::readText(fifo); });
    writeFileAtomically(fifo, "through the pipe");
    reader.join();
    EXPECT_EQ(received, "through the pipe");
    EXPECT_TRUE(S_ISFIFO(statOf(fifo, false).st_mode));
    EXPECT_EQ(tmp.entries(), std::vector<std::string>{"pipe"});
}

TEST(AtomicOutput, ASymlinkToAFifoIsWrittenThrough) {
    test::TempDir tmp;
    const std::string fifo = tmp.file("pipe");
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    ASSERT_EQ(::symlink("pipe", tmp.file("out.png").c_str()), 0);
    std::string received;
    std::thread reader([&] { received = test::readText(fifo); });
    writeFileAtomically(tmp.file("out.png"), "png bytes");
    reader.join();
    EXPECT_EQ(received, "png bytes");
    EXPECT_TRUE(S_ISFIFO(statOf(fifo, false).st_mode));
    EXPECT_TRUE(S_ISLNK(statOf(tmp.file("out.png"), false).st_mode));
}

TEST(AtomicOutput, ADescriptorPathWritesToThatDescriptorKeepingAppendMode) {
    // /proc/self/fd/N (and /dev/stdout, /dev/fd/N) name an open descriptor: written as it
    // is, so `tool ... -o /dev/stdout >> log` appends instead of truncating or replacing.
    test::TempDir tmp;
    const std::string log = tmp.file("log.txt");
    test::writeText(log, "old;");
    const int fd = ::open(log.c_str(), O_WRONLY | O_APPEND);
    ASSERT_GE(fd, 0);
    writeFileAtomically("/proc/self/fd/" + std::to_string(fd), "new");
    ::close(fd);
    EXPECT_EQ(test::readText(log), "old;new");
    EXPECT_EQ(tmp.entries(), std::vector<std::string>{"log.txt"});
}

TEST(AtomicOutput, KeepsTheReplacedFilesMode) {
    test::TempDir tmp;
    const std::string path = tmp.file("shared.pcd");
    test::writeText(path, "old");
    ASSERT_EQ(::chmod(path.c_str(), 0640), 0);
    writeFileAtomically(path, "new");
    EXPECT_EQ(statOf(path).st_mode & 07777, 0640u);
    ASSERT_EQ(::chmod(path.c_str(), 0604), 0);
    writeFileAtomically(path, "newer");
    EXPECT_EQ(statOf(path).st_mode & 07777, 0604u);
    EXPECT_EQ(test::readText(path), "newer");
}

TEST(AtomicOutput, KeepsTheReplacedFilesOwnerWherePermitted) {
    test::TempDir tmp;
    const std::string path = tmp.file("theirs.pcd");
    test::writeText(path, "old");
    // As root (CI) the file is handed to another user first, and must stay theirs; as any
    // other user only its own ids are possible, and they must stay.
    const uid_t owner = ::geteuid() == 0 ? 65534 : ::geteuid();
    const gid_t group = ::geteuid() == 0 ? 65534 : ::getegid();
    ASSERT_EQ(::chown(path.c_str(), owner, group), 0);
    writeFileAtomically(path, "new");
    EXPECT_EQ(statOf(path).st_uid, owner);
    EXPECT_EQ(statOf(path).st_gid, group);
}

TEST(AtomicOutput, RefusesAFileWithOtherHardLinks) {
    test::TempDir tmp;
    test::writeText(tmp.file("a.pcd"), "shared");
    ASSERT_EQ(::link(tmp.file("a.pcd").c_str(), tmp.file("b.pcd").c_str()), 0);
    EXPECT_EQ(messageOf(tmp.file("a.pcd")),
              tmp.file("a.pcd") +
                  ": has 2 hard links; replacing it would leave the other names with the old "
                  "contents: remove it first or write to another name");
    EXPECT_EQ(test::readText(tmp.file("a.pcd")), "shared");
    EXPECT_EQ(test::readText(tmp.file("b.pcd")), "shared");
    EXPECT_EQ(tmp.entries(), (std::vector<std::string>{"a.pcd", "b.pcd"}));
}

TEST(AtomicOutput, RefusesADirectory) {
    test::TempDir tmp;
    ASSERT_EQ(::mkdir(tmp.file("d").c_str(), 0755), 0);
    EXPECT_EQ(messageOf(tmp.file("d")), tmp.file("d") + ": is a directory, expected a file name");
}

// Runs `body` in a child process and returns its wait status.
template <typename Body>
int statusOfChild(Body body) {
    pid_t child = ::fork();
    if (child == 0) {
        struct rlimit noCore {
            0, 0
        };
        ::setrlimit(RLIMIT_CORE, &noCore);  // QUIT, XFSZ would dump one into the build tree
        body();
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    return status;
}

TEST(AtomicOutput, EveryEndingSignalLeavesNoTemporaryFile) {
    for (int sig :
         {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM, SIGPIPE, SIGXFSZ}) {
        SCOPED_TRACE(::strsignal(sig));
        test::TempDir tmp;
        test::writeText(tmp.file("big.pcd"), "old");
        const int status = statusOfChild([&] {
            ::signal(sig, SIG_DFL);  // as a tool starts, whatever the test runner set
            removeTemporaryFilesOnSignal();
            AtomicOutput out(tmp.file("big.pcd"));
            out.write("half a file");
            ::raise(sig);  // as if the user pressed Ctrl-C here
        });
        ASSERT_TRUE(WIFSIGNALED(status));
        EXPECT_EQ(WTERMSIG(status), sig);
        EXPECT_EQ(tmp.entries(), std::vector<std::string>{"big.pcd"});
        EXPECT_EQ(test::readText(tmp.file("big.pcd")), "old");
    }
}

TEST(AtomicOutput, AFileSizeLimitMidWriteLeavesNoTemporaryFile) {
    // `ulimit -f`: the kernel sends SIGXFSZ, or, where it is ignored, write() fails with
    // EFBIG; either way the temporary file goes and the old output stays.
    for (bool ignoreSignal : {false, true}) {
        SCOPED_TRACE(ignoreSignal ? "SIGXFSZ ignored" : "SIGXFSZ default");
        test::TempDir tmp;
        test::writeText(tmp.file("out.pcd"), "old");
        const int status = statusOfChild([&] {
            ::signal(SIGXFSZ, ignoreSignal ? SIG_IGN : SIG_DFL);
            removeTemporaryFilesOnSignal();
            struct rlimit limit {
                4096, 4096
            };
            ::setrlimit(RLIMIT_FSIZE, &limit);
            try {
                writeFileAtomically(tmp.file("out.pcd"), std::string(1 << 20, 'x'));
            } catch (const InternalError&) {
                ::_exit(7);  // the write failed and said so
            }
        });
        if (ignoreSignal) {
            ASSERT_TRUE(WIFEXITED(status));
            EXPECT_EQ(WEXITSTATUS(status), 7);
        } else {
            ASSERT_TRUE(WIFSIGNALED(status));
            EXPECT_EQ(WTERMSIG(status), SIGXFSZ);
        }
        EXPECT_EQ(tmp.entries(), std::vector<std::string>{"out.pcd"});
        EXPECT_EQ(test::readText(tmp.file("out.pcd")), "old");
    }
}

}  // namespace
}  // namespace bde::io
