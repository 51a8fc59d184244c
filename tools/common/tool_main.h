// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The skeleton every bde-* tool shares (PDAL's Kernel idea): parse with CLI11, run, and
// turn any exception into one stderr line "<tool>: error: <message>" and the exit codes of
// docs/architecture.md: 0 success, 1 bad usage, 2 bad input data, 3 internal failure.

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <iostream>
#include <new>
#include <string>
#include <type_traits>

#include <CLI/CLI.hpp>

#include "bde/core/error.h"
#include "bde/core/limits.h"
#include "bde/core/threads.h"
#include "bde/io/atomic_output.h"
#include "bde/version.h"

#include "progress_bar.h"

namespace bde::tool {

enum ExitCode { kSuccess = 0, kUsage = 1, kBadInput = 2, kInternal = 3 };

/// Prints "<tool>: error: <message>" on stderr.
inline void printError(const std::string& tool, const std::string& message) {
    endProgressLine();
    std::cerr << tool << ": error: " << message << '\n';
}

/// Adds --version to app (printing "<tool> <version>").
inline void addVersionFlag(CLI::App& app, const std::string& tool) {
    app.set_version_flag("--version", tool + " " + BDE_VERSION_STRING);
}

/// --threads N, the run's thread budget for every phase (bde/core/threads.h): 0 (every
/// core, or OMP_NUM_THREADS) to kMaxThreads, set as soon as it is parsed. `threads` (an
/// int or a std::optional<int>) also gets the value.
template <class Threads>
CLI::Option* addThreadsOption(CLI::App& app, Threads& threads, const std::string& what) {
    CLI::Option* option =
        app.add_option("--threads", threads, what)
            ->check(CLI::Range(0, kMaxThreads).description(""))
            ->each([](const std::string& value) { setThreadBudget(std::stoi(value)); });
    if constexpr (std::is_same_v<Threads, int>) option->capture_default_str();
    return option;
}

/// True when stderr is a terminal (progress bars and colours only then).
inline bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

/// --progress[=lines], as every tool with long phases takes it; `progress` gets "true"
/// (the bare flag), "bars" or "lines" (left empty when the option is not given).
inline CLI::Option* addProgressFlag(CLI::App& app, std::string& progress) {
    const CLI::Validator style(
        [](std::string& value) -> std::string {
            if (value == "true" || value == "bars" || value == "lines") return {};
            return "expected --progress alone or --progress=lines, not '" + value + "'";
        },
        "", "progress style");
    return app
        .add_flag("--progress", progress,
                  "progress bars on stderr even when it is not a terminal (on one, phases "
                  "longer than half a second show one anyway); --progress=lines: for "
                  "programs, a line 'progress FRACTION PHASE' per percent of every phase")
        ->check(style)
        ->option_text("[=lines]");
}

/// The progress bars of this run: with --progress, or on a terminal; never with -q.
inline ProgressBars progressBars(const std::string& tool, const std::string& progress, bool quiet) {
    return ProgressBars(tool, progressStyle(progress), quiet, stderrIsTerminal());
}

/// Parses argv into app, then calls run(); maps every outcome to an exit code. CLI11's own
/// codes (100 and up) never escape: help and version are 0, any parse error is 1.
/// PCL's tools take long options with one dash (-radius 0.01); BDE's take two. Returns the
/// option a single-dash argument means ("--radius"), or "" when it is not one.
inline std::string pclStyleOption(CLI::App& app, const std::string& arg) {
    if (arg.size() < 3 || arg[0] != '-' || arg[1] == '-' || !std::isalpha((unsigned char)arg[1]))
        return "";
    const std::string name = "--" + arg.substr(1, arg.find('=') - 1);
    return app.get_option_no_throw(name) ? name : "";
}

// The tool whose run() is under way, for endedDuringRun.
inline std::string& runningTool() {
    static std::string name;
    return name;
}

// At exit() during run(): a library ended the process (libgomp prints "Thread creation
// failed" and calls exit(1)). Say so in the tools' own words, remove what was being
// written, and end with the internal-failure code.
inline void endedDuringRun() {
    if (runningTool().empty()) return;
    io::removeOpenTemporaryFiles();
    const std::string line = runningTool() +
                             ": error: a library ended the run (its message is above; after "
                             "libgomp's, try fewer --threads)\n";
    [[maybe_unused]] const ssize_t written = ::write(2, line.data(), line.size());
    ::_exit(kInternal);
}

inline int runTool(const std::string& tool, CLI::App& app, int argc, char** argv,
                   const std::function<void()>& run) {
    io::removeTemporaryFilesOnSignal();
    static const bool atExit = std::atexit(endedDuringRun) == 0;
    (void)atExit;
    for (int k = 1; k < argc; ++k)
        if (const std::string option = pclStyleOption(app, argv[k]); !option.empty()) {
            printError(tool, std::string(argv[k]) + ": BDE options take two dashes: " + option);
            return kUsage;
        }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        app.exit(e);
        return kSuccess;
    } catch (const CLI::CallForAllHelp& e) {
        app.exit(e);
        return kSuccess;
    } catch (const CLI::CallForVersion& e) {
        app.exit(e);
        return kSuccess;
    } catch (const CLI::ParseError& e) {
        printError(tool, std::string(e.what()) + " (see " + tool + " --help)");
        return kUsage;
    }
    try {
        runningTool() = tool;
        run();
        runningTool().clear();
        return kSuccess;
    } catch (const UsageError& e) {
        runningTool().clear();
        printError(tool, e.what());
        return kUsage;
    } catch (const InputError& e) {
        runningTool().clear();
        printError(tool, e.what());
        return kBadInput;
    } catch (const std::bad_alloc&) {
        runningTool().clear();
        printError(tool, "out of memory");
        return kInternal;
    } catch (const std::exception& e) {
        runningTool().clear();
        printError(tool, e.what());
        return kInternal;
    }
}

}  // namespace bde::tool
