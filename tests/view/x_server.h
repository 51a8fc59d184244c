// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// An X display for the viewer's tests: the one in DISPLAY if set, else an Xvfb
// started for the test run (as xvfb-run -a would); without either every test fails with
// the reason, so the suite never passes without having run them.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

namespace bde::test {

/// Set up once per test executable (see main in view_test.cpp).
class XServer : public ::testing::Environment {
  public:
    void SetUp() override {
        // A DISPLAY that does not answer fails the tests with bde-view's own message.
        if (const char* d = std::getenv("DISPLAY"); d && *d) return;
        startXvfb();
    }
    void TearDown() override {
        if (pid_ > 0) {
            ::kill(pid_, SIGTERM);
            ::waitpid(pid_, nullptr, 0);
        }
    }
    /// Empty when a display is there; else why not, for the tests' failure message.
    static const std::string& missing() { return missing_; }

  private:
    // Tries free display numbers (test processes run in parallel, and Xvfb's own
    // -displayfd choice races between them) until one Xvfb comes up. It is up when it
    // writes its display number to -displayfd, which it does once it accepts clients: a
    // busy machine makes that slower, never a test start too early (a socket file can
    // exist before its server listens).
    void startXvfb() {
        for (int attempt = 0; attempt < 20; ++attempt) {
            const int n = 100 + int((unsigned(::getpid()) * 7u + unsigned(attempt) * 131u) % 800u);
            const std::string lock = "/tmp/.X" + std::to_string(n) + "-lock";
            if (::access(lock.c_str(), F_OK) == 0) continue;
            int ready[2];
            if (::pipe(ready) != 0) break;
            pid_ = ::fork();
            if (pid_ == 0) {
                ::close(ready[0]);
                const std::string display = ":" + std::to_string(n);
                const std::string fd = std::to_string(ready[1]);
                std::freopen("/dev/null", "w", stderr);
                // -noreset: an X server resets when its last client leaves, and a bde-view
                // that connects during the reset fails ("bad X server connection"), which
                // a busy machine made likely between two tests' runs.
                ::execlp("Xvfb", "Xvfb", display.c_str(), "-displayfd", fd.c_str(), "-noreset",
                         "-screen", "0", "1280x1024x24", "-nolisten", "tcp",
                         static_cast<char*>(nullptr));
                ::_exit(127);
            }
            ::close(ready[1]);
            const bool up = pid_ > 0 && readsDisplayNumber(ready[0]);  // EOF: it gave up
            ::close(ready[0]);
            if (up) {
                ::setenv("DISPLAY", (":" + std::to_string(n)).c_str(), 1);
                return;
            }
            if (pid_ > 0) {
                ::kill(pid_, SIGKILL);
                ::waitpid(pid_, nullptr, 0);
            }
            pid_ = -1;
        }
        missing_ =
            "no X display: DISPLAY is unset and Xvfb (Debian package xvfb) could not be "
            "started";
    }

    // Blocks until the server writes a newline-terminated display number, or exits.
    static bool readsDisplayNumber(int fd) {
        std::string text;
        char c;
        for (;;) {
            const ssize_t got = ::read(fd, &c, 1);
            if (got < 0 && errno == EINTR) continue;
            if (got <= 0) return false;
            if (c == '\n') return !text.empty();
            text += c;
        }
    }

    pid_t pid_ = -1;
    static inline std::string missing_;
};

}  // namespace bde::test
