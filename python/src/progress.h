// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The Progress of a long Python call (reading, writing, normals, orientation, building and
// rendering a scene): at each report it takes the GIL, lets Python run its signal handlers
// (Ctrl-C raises KeyboardInterrupt there), then calls the Python callable
// callback(fraction, phase) if one was given. BDE reports on the thread that started the
// work, with the GIL released. What either raises stops the work (bde/core/progress.h: at
// once, or at the end of the parallel loop it is in) and comes out of the call.

#include <string>
#include <utility>

#include <pybind11/pybind11.h>

#include "bde/core/progress.h"

namespace bde::python {

namespace py = pybind11;

/// Raises (as py::error_already_set) what a signal handler raised, if one ran: call with
/// the GIL held, between chunks of work that has no Progress.
inline void checkSignals() {
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

class PythonProgress {
  public:
    explicit PythonProgress(py::object callback) : callback_(std::move(callback)) {}
    PythonProgress(const PythonProgress&) = delete;
    PythonProgress& operator=(const PythonProgress&) = delete;

    /// The Progress of one phase. Used only while this object lives (the call's length).
    Progress phase(const char* name) const {
        const py::object* callback = &callback_;
        return [callback, name](double fraction) {
            py::gil_scoped_acquire gil;
            checkSignals();
            if (!callback->is_none()) (*callback)(fraction, name);
        };
    }

  private:
    py::object callback_;
};

}  // namespace bde::python
