// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// bde._bde: the compiled half of the Python module `bde` (the other half, the Cloud class
// and the user-facing functions over clouds, is bde/__init__.py). BDE's exceptions become
// bde.InputError, bde.UsageError and bde.InternalError, all derived from bde.Error.

#include "bde/core/error.h"
#include "bde/core/limits.h"
#include "bde/core/threads.h"
#include "bde/version.h"

#include "bindings.h"

namespace bde::python {

namespace {

// A Python exception class bde.<name> with the given bases. Created once and kept for the
// life of the process (the module is never unloaded).
PyObject* newException(py::module_& m, const char* name, PyObject* bases, const char* doc) {
    const std::string qualified = std::string("bde.") + name;
    PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases, nullptr);
    if (!type) throw py::error_already_set();
    m.add_object(name, py::handle(type));
    return type;
}

void bindErrors(py::module_& m) {
    static PyObject* error =
        newException(m, "Error", PyExc_Exception,
                     "Base class of everything BDE raises. The message is one line "
                     "naming the file, the line or byte and the field.");
    static PyObject* input = newException(
        m, "InputError",
        py::make_tuple(py::handle(error), py::handle(PyExc_ValueError)).release().ptr(),
        "The input data is bad: a malformed, truncated or inconsistent file (the tools' exit 2).");
    static PyObject* usage = newException(
        m, "UsageError",
        py::make_tuple(py::handle(error), py::handle(PyExc_ValueError)).release().ptr(),
        "Something impossible was asked: an option out of range, an unsupported combination "
        "(the tools' exit 1).");
    static PyObject* internal = newException(
        m, "InternalError",
        py::make_tuple(py::handle(error), py::handle(PyExc_RuntimeError)).release().ptr(),
        "A broken invariant inside BDE or a failing system call (the tools' exit 3).");
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const InputError& e) {
            PyErr_SetString(input, e.what());
        } catch (const UsageError& e) {
            PyErr_SetString(usage, e.what());
        } catch (const InternalError& e) {
            PyErr_SetString(internal, e.what());
        } catch (const Error& e) {
            PyErr_SetString(error, e.what());
        }
    });
}

}  // namespace
// BDE's thread rule (bde/core/threads.h) from Python: one budget for every call.
void bindThreads(py::module_& m) {
    m.def(
        "set_threads",
        [](int threads) {
            if (threads < 0 || threads > kMaxThreads)
                throw py::value_error("threads: expected 0 (all cores) to " +
                                      std::to_string(kMaxThreads) + ", got " +
                                      std::to_string(threads));
            setThreadBudget(threads);
        },
        "Sets the threads every later call from this Python thread runs on (tree builds, "
        "normals, queries, renders); a call's own threads= wins for that call. 0 leaves the "
        "budget as it is (every core, or OMP_NUM_THREADS).",
        py::arg("threads"));
    m.def("threads", &threadBudget,
          "The threads a call from this Python thread runs on when it is given no threads=.");
}

}  // namespace bde::python

PYBIND11_MODULE(_bde, m) {
    namespace bp = bde::python;
    m.doc() = "BDE's C++ core (clouds, normals, trees, rendering); use it through `import bde`.";
    m.attr("__version__") = BDE_VERSION_STRING;
    bp::bindErrors(m);
    bp::bindScene(m);  // first: clouds carry CloudObject, bound here
    bp::bindClouds(m);
    bp::bindNormals(m);
    bp::bindTrees(m);
    bp::bindThreads(m);
}
