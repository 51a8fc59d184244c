// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// Clouds between Python and C++: reading and writing every format, and the conversion
// between a Python bde.Cloud (numpy arrays as attributes, bde/__init__.py) and a
// bde::PointCloud. Read arrays are handed to numpy without a copy; writing copies the
// arrays once into the C++ cloud, which owns its storage.

#include <optional>
#include <string>
#include <utility>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bde/core/error.h"
#include "bde/io/cloud_io.h"

#include "arrays.h"
#include "bindings.h"
#include "progress.h"

namespace bde::python {
namespace {

py::object optionalRows3(std::vector<float>&& v) {
    return v.empty() ? py::object(py::none()) : py::object(adoptRows3(std::move(v)));
}
template <class T>
py::object optionalColumn(std::vector<T>&& v) {
    return v.empty() ? py::object(py::none()) : py::object(adoptColumn(std::move(v)));
}

// The attributes of a bde.Cloud, by name, as bde/__init__.py defines them.
py::dict cloudAttributes(PointCloud&& c) {
    py::dict d;
    d["positions"] = adoptRows3(std::move(c.positions));
    d["normals"] = optionalRows3(std::move(c.normals));
    d["colors"] =
        c.colors.empty() ? py::object(py::none()) : py::object(adoptRows3(std::move(c.colors)));
    d["radii"] = optionalColumn(std::move(c.radii));
    d["curvature"] = optionalColumn(std::move(c.curvature));
    d["intensity"] = optionalColumn(std::move(c.intensity));
    d["object_index"] = optionalColumn(std::move(c.objectIndex));
    py::dict extras;  // insertion order is the file's column order
    for (ExtraField& e : c.extras)
        extras[py::str(e.name)] = e.isDouble ? py::object(adoptColumn(std::move(e.doubles)))
                                             : py::object(adoptColumn(std::move(e.values)));
    d["extras"] = extras;
    d["origin"] = Eigen::Vector3d(c.origin);
    d["grid"] = c.grid.empty() ? py::object(py::none())
                               : py::object(py::make_tuple(Eigen::Vector3d(c.grid.scale),
                                                           Eigen::Vector3d(c.grid.offset)));
    d["sensor_origin"] = Eigen::Vector3f(c.viewpoint.position);
    const Eigen::Quaternionf& q = c.viewpoint.orientation;
    d["sensor_orientation"] = Eigen::Vector4f(q.w(), q.x(), q.y(), q.z());
    d["width"] = c.width;
    d["height"] = c.height;
    d["pinhole"] = c.pinhole ? py::cast(*c.pinhole) : py::object(py::none());
    d["objects"] = py::cast(c.objects);
    return d;
}

template <class T>
std::vector<T> perPoint(const py::handle& cloud, const char* name, std::size_t n, int columns) {
    const py::object value = cloud.attr(name);
    if (value.is_none()) return {};
    const auto a = py::cast<InArray<T>>(value);
    checkPerPoint(a, n, columns, std::string("Cloud.") + name);
    return toVector(a);
}

Eigen::Vector3d vector3d(const py::handle& value, const char* what) {
    const auto a = py::cast<InArray<double>>(value);
    if (a.size() != 3)
        throw py::value_error(std::string(what) + ": expected 3 numbers, got shape " +
                              shapeText(a));
    return {a.data()[0], a.data()[1], a.data()[2]};
}

std::vector<ExtraField> extrasOf(const py::handle& cloud, std::size_t n) {
    std::vector<ExtraField> extras;
    for (const auto& [key, value] : py::cast<py::dict>(cloud.attr("extras"))) {
        ExtraField e;
        e.name = py::cast<std::string>(key);
        const auto array = py::cast<py::array>(value);
        const std::string what = "Cloud.extras['" + e.name + "']";
        checkPerPoint(array, n, 1, what);
        // float64 columns stay double (PCD F 8, PLY double, LAS gps_time); the rest float.
        e.isDouble = array.dtype().is(py::dtype::of<double>());
        if (e.isDouble)
            e.doubles = toVector(py::cast<InArray<double>>(array));
        else
            e.values = toVector(py::cast<InArray<float>>(array));
        extras.push_back(std::move(e));
    }
    return extras;
}

void readViewpointAndLayout(const py::handle& cloud, PointCloud& c) {
    c.origin = vector3d(cloud.attr("origin"), "Cloud.origin");
    const py::object grid = cloud.attr("grid");
    if (!grid.is_none()) {
        const auto parts = py::cast<py::tuple>(grid);
        if (parts.size() != 2)
            throw py::value_error("Cloud.grid: expected (scale, offset) or None");
        c.grid.scale = vector3d(parts[0], "Cloud.grid scale");
        c.grid.offset = vector3d(parts[1], "Cloud.grid offset");
    }
    c.viewpoint.position =
        vector3d(cloud.attr("sensor_origin"), "Cloud.sensor_origin").cast<float>();
    const auto q = py::cast<InArray<double>>(cloud.attr("sensor_orientation"));
    if (q.size() != 4)
        throw py::value_error(
            "Cloud.sensor_orientation: expected 4 numbers (w, x, y, z), got shape " + shapeText(q));
    c.viewpoint.orientation = Eigen::Quaternionf(float(q.data()[0]), float(q.data()[1]),
                                                 float(q.data()[2]), float(q.data()[3]));
    c.width = py::cast<std::uint32_t>(cloud.attr("width"));
    c.height = py::cast<std::uint32_t>(cloud.attr("height"));
    const py::object pinhole = cloud.attr("pinhole");
    if (!pinhole.is_none()) c.pinhole = py::cast<Pinhole>(pinhole);
    c.objects = py::cast<std::vector<CloudObject>>(cloud.attr("objects"));
}

}  // namespace

PointCloud cloudFromPython(const py::handle& cloud) {
    PointCloud c;
    const auto positions = py::cast<InArray<float>>(cloud.attr("positions"));
    const std::size_t n = rowsOf3(positions, "Cloud.positions");
    c.positions = toVector(positions);
    c.normals = perPoint<float>(cloud, "normals", n, 3);
    c.colors = perPoint<std::uint8_t>(cloud, "colors", n, 3);
    c.radii = perPoint<float>(cloud, "radii", n, 1);
    c.curvature = perPoint<float>(cloud, "curvature", n, 1);
    c.intensity = perPoint<float>(cloud, "intensity", n, 1);
    c.objectIndex = perPoint<std::uint32_t>(cloud, "object_index", n, 1);
    c.extras = extrasOf(cloud, n);
    readViewpointAndLayout(cloud, c);
    if (c.width == 0) c.width = std::uint32_t(n);
    try {
        c.validate();  // object indices in range, width x height = N
    } catch (const InternalError& e) {
        throw py::value_error(std::string("Cloud: ") + e.what());
    }
    return c;
}

namespace {

io::ReadOptions readOptions(const std::optional<std::string>& format, bool keepInvalid) {
    io::ReadOptions options;
    if (format) options.format = io::parseFormat(*format);
    options.keepInvalid = keepInvalid;
    return options;
}

// An encoding name; none: the format's own (binary, or ASCII for the text formats).
io::Encoding parseEncoding(const std::optional<std::string>& given, io::Format format) {
    const bool text = format == io::Format::Bde || format == io::Format::Xyz;
    if (!given) return text ? io::Encoding::Ascii : io::Encoding::Binary;
    const std::string& name = *given;
    if (name == "ascii") return io::Encoding::Ascii;
    if (name == "binary") return io::Encoding::Binary;
    if (name == "binary_compressed") return io::Encoding::BinaryCompressed;
    throw UsageError("encoding '" + name + "': expected ascii, binary or binary_compressed");
}

py::tuple readResult(PointCloud&& cloud, io::ReadReport&& report) {
    return py::make_tuple(cloudAttributes(std::move(cloud)), std::move(report));
}

void bindPinhole(py::module_& m) {
    py::class_<Pinhole>(m, "Pinhole",
                        "The pinhole of the depth camera an organized cloud came from, fitted "
                        "to its grid: point (x, y, z) of the camera's frame (x right, y down, z "
                        "forward) lies at column fx x / z + cx, row fy y / z + cy.")
        .def(py::init<>())
        .def_readwrite("fx", &Pinhole::fx)
        .def_readwrite("fy", &Pinhole::fy)
        .def_readwrite("cx", &Pinhole::cx)
        .def_readwrite("cy", &Pinhole::cy)
        .def_readwrite("width", &Pinhole::width)
        .def_readwrite("height", &Pinhole::height)
        .def_property(
            "position", [](const Pinhole& p) { return Eigen::Vector3f(p.pose.position); },
            [](Pinhole& p, const Eigen::Vector3f& v) { p.pose.position = v; },
            "The camera's position in cloud coordinates.")
        .def_property(
            "orientation",
            [](const Pinhole& p) {
                const Eigen::Quaternionf& q = p.pose.orientation;
                return Eigen::Vector4f(q.w(), q.x(), q.y(), q.z());
            },
            [](Pinhole& p, const Eigen::Vector4f& q) {
                p.pose.orientation = Eigen::Quaternionf(q[0], q[1], q[2], q[3]);
            },
            "The camera's orientation in cloud coordinates (w, x, y, z).")
        .def("__repr__", [](const Pinhole& p) {
            return "<Pinhole " + std::to_string(p.width) + " x " + std::to_string(p.height) +
                   ", fx " + std::to_string(p.fx) + ", fy " + std::to_string(p.fy) + ">";
        });
}

void bindReport(py::module_& m) {
    py::class_<io::ReadReport>(m, "ReadReport", "What reading a cloud found.")
        .def_property_readonly(
            "format", [](const io::ReadReport& r) { return io::formatName(r.format); },
            "The file's format: 'bde', 'pcd', 'ply', 'xyz' or 'las'.")
        .def_readonly("encoding", &io::ReadReport::encoding, "'ascii', 'binary', ...")
        .def_readonly("points_read", &io::ReadReport::pointsRead, "Points in the file.")
        .def_readonly("invalid_dropped", &io::ReadReport::invalidDropped,
                      "Points with NaN/Inf coordinates removed.")
        .def_readonly("invalid_kept", &io::ReadReport::invalidKept,
                      "The same, kept because of keep_invalid.")
        .def_readonly("notes", &io::ReadReport::notes,
                      "What was skipped or not representable, one line each.")
        .def("__repr__", [](const io::ReadReport& r) {
            return "<ReadReport " + io::formatName(r.format) + " " + r.encoding + ", " +
                   std::to_string(r.pointsRead) + " points, " + std::to_string(r.notes.size()) +
                   " notes>";
        });
}

}  // namespace

void bindClouds(py::module_& m) {
    bindPinhole(m);
    bindReport(m);
    m.def("formats", &io::formatNames, "The names of the cloud formats BDE reads and writes.");
    m.def(
        "_read",
        [](const std::string& path, std::optional<std::string> format, bool keepInvalid,
           py::object callback) {
            PythonProgress progress(std::move(callback));
            io::ReadOptions options = readOptions(format, keepInvalid);
            options.progress = progress.phase("reading");
            io::ReadReport report;
            PointCloud cloud;
            {
                py::gil_scoped_release release;
                cloud = io::readCloud(path, options, &report);
            }
            return readResult(std::move(cloud), std::move(report));
        },
        py::arg("path"), py::arg("format") = py::none(), py::arg("keep_invalid") = false,
        py::arg("progress") = py::none());
    m.def(
        "_decode",
        [](const py::bytes& data, const std::string& name, std::optional<std::string> format,
           bool keepInvalid, py::object callback) {
            PythonProgress progress(std::move(callback));
            io::ReadOptions options = readOptions(format, keepInvalid);
            options.progress = progress.phase("reading");
            const std::string_view bytes = data;  // alive: `data` is held by the caller
            io::ReadReport report;
            PointCloud cloud;
            {
                py::gil_scoped_release release;
                cloud = io::readCloudFromMemory(bytes, name, options, &report);
            }
            return readResult(std::move(cloud), std::move(report));
        },
        py::arg("data"), py::arg("name"), py::arg("format") = py::none(),
        py::arg("keep_invalid") = false, py::arg("progress") = py::none());
    m.def(
        "_write",
        [](const py::handle& cloudObject, const std::string& path,
           std::optional<std::string> format, const std::optional<std::string>& encoding,
           py::object callback) {
            const PointCloud cloud = cloudFromPython(cloudObject);
            PythonProgress progress(std::move(callback));
            io::WriteOptions options;
            options.progress = progress.phase("writing");
            if (format) options.format = io::parseFormat(*format);
            // writeCloud writes BDE and XYZ as ASCII whatever the encoding (as the tools).
            options.encoding = parseEncoding(encoding, io::Format::Pcd);
            std::vector<std::string> notes;
            {
                py::gil_scoped_release release;
                io::writeCloud(cloud, path, options, &notes);
            }
            return notes;
        },
        py::arg("cloud"), py::arg("path"), py::arg("format") = py::none(),
        py::arg("encoding") = py::none(), py::arg("progress") = py::none());
    m.def(
        "_encode",
        [](const py::handle& cloudObject, const std::string& format,
           const std::optional<std::string>& encoding) {
            const PointCloud cloud = cloudFromPython(cloudObject);
            const io::Format f = io::parseFormat(format);
            const io::Encoding e = parseEncoding(encoding, f);
            std::vector<std::string> notes;
            std::string bytes;
            {
                py::gil_scoped_release release;
                bytes = io::encodeCloud(cloud, f, e, &notes);
            }
            return py::make_tuple(py::bytes(bytes), notes);
        },
        py::arg("cloud"), py::arg("format"), py::arg("encoding") = py::none());
}

}  // namespace bde::python
