// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Progress reports to a Python callable, callback(fraction, phase), for the long calls
// (reading, writing, normals, orientation, building and rendering a scene). BDE reports on
// the thread that started the work, with the GIL released: each report takes the GIL for
// the call. An exception the callable raises cannot stop the work halfway (it runs inside
// OpenMP loops); it is kept, no further reports are made, and it is raised when the work
// returns (rethrow()).

#include <memory>
#include <string>
#include <utility>

#include <pybind11/pybind11.h>

#include "bde/core/progress.h"

namespace bde::python {

namespace py = pybind11;

class PythonProgress {
  public:
    explicit PythonProgress(py::object callback) : state_(std::make_shared<State>()) {
        state_->callback = std::move(callback);
    }
    PythonProgress(const PythonProgress&) = delete;
    PythonProgress& operator=(const PythonProgress&) = delete;

    /// The Progress of one phase (empty without a callback).
    Progress phase(const char* name) const {
        if (state_->callback.is_none()) return {};
        std::shared_ptr<State> state = state_;
        return [state, name](double fraction) {
            py::gil_scoped_acquire gil;
            if (state->error) return;
            try {
                state->callback(fraction, name);
            } catch (py::error_already_set& e) {
                state->error = std::make_unique<py::error_already_set>(std::move(e));
            }
        };
    }

    /// Raises what the callback raised, if it did (with the GIL held).
    void rethrow() {
        if (state_->error) {
            py::error_already_set e = std::move(*state_->error);
            state_->error.reset();
            throw e;
        }
    }

  private:
    // Shared with the Progress functions, which may be the last to let go of it, with or
    // without the GIL: its Python objects are released with the GIL taken.
    struct State {
        py::object callback;
        std::unique_ptr<py::error_already_set> error;
        ~State() {
            py::gil_scoped_acquire gil;
            callback = py::object();
            error.reset();
        }
    };
    std::shared_ptr<State> state_;
};

}  // namespace bde::python
