// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the whole-process cases share: a folder for their files, and a timed command.

#include <string>

namespace bde::bench {

/// The folder a case writes its files in: the one given (kept), or a new temporary one
/// (bde-bench-XXXXXX, removed with this object).
class WorkDir {
  public:
    explicit WorkDir(const std::string& given = "");
    ~WorkDir();
    WorkDir(const WorkDir&) = delete;
    WorkDir& operator=(const WorkDir&) = delete;

    const std::string& path() const { return path_; }
    std::string file(const std::string& name) const { return path_ + "/" + name; }

  private:
    std::string path_;
    bool owned_;
};

/// Runs `command` through the shell, its output discarded; returns its wall time in
/// seconds. Throws InternalError if it fails.
double timeCommand(const std::string& command);

/// True if `tool` is on the PATH.
bool haveTool(const std::string& tool);

}  // namespace bde::bench
