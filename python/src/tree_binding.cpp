// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The two k-d trees for Python: bde.PointTree (exact k-NN and radius queries over many
// query points at once) and bde.SurfelTree (closest-hit and any-hit ray casting of many
// rays at once), each query batch run over OpenMP threads with the GIL released, writing
// straight into the numpy arrays it returns.

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bde/core/error.h"
#include "bde/core/threads.h"
#include "bde/kdtree/point_tree.h"
#include "bde/kdtree/surfel_bvh.h"
#include "bde/kdtree/surfel_radius.h"
#include "bde/kdtree/surfel_tree.h"

#include "arrays.h"
#include "bindings.h"

namespace bde::python {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// The k nearest of each query into rows of k (missing neighbours: index -1, distance inf).
py::tuple knnQueries(const kdtree::PointTree& tree, const InArray<float>& queries, std::size_t k,
                     int threads) {
    const std::size_t m = rowsOf3(queries, "queries", true);
    const bool single = queries.ndim() == 1;
    std::vector<std::int64_t> indices(m * k, -1);
    std::vector<float> sqDistances(m * k, kInf);
    {
        py::gil_scoped_release release;
        const ThreadBudget budget(threads);
        const float* q = queries.data();
#pragma omp parallel
        {
            std::vector<std::uint32_t> found(k);
            std::vector<float> distances(k);
#pragma omp for schedule(dynamic, 256)
            for (std::int64_t i = 0; i < std::int64_t(m); ++i) {
                const std::size_t got =
                    kdtree::knnSearch(tree, q + 3 * i, k, found.data(), distances.data());
                for (std::size_t j = 0; j < got; ++j) {
                    indices[i * k + j] = found[j];
                    sqDistances[i * k + j] = distances[j];
                }
            }
        }
    }
    if (single)
        return py::make_tuple(adoptColumn(std::move(indices)), adoptColumn(std::move(sqDistances)));
    const std::vector<py::ssize_t> shape = {py::ssize_t(m), py::ssize_t(k)};
    return py::make_tuple(adopt(std::move(indices), shape), adopt(std::move(sqDistances), shape));
}

py::tuple radiusArrays(const std::vector<kdtree::Neighbor>& found) {
    std::vector<std::int64_t> indices(found.size());
    std::vector<float> sqDistances(found.size());
    for (std::size_t j = 0; j < found.size(); ++j) {
        indices[j] = found[j].index;
        sqDistances[j] = found[j].sqDistance;
    }
    return py::make_tuple(adoptColumn(std::move(indices)), adoptColumn(std::move(sqDistances)));
}

// Every point strictly within the radius of each query, closest first.
py::tuple radiusQueries(const kdtree::PointTree& tree, const InArray<float>& queries, float radius,
                        int threads) {
    if (!(radius >= 0)) throw UsageError("radius: expected a distance >= 0");
    const std::size_t m = rowsOf3(queries, "queries", true);
    std::vector<std::vector<kdtree::Neighbor>> found(m);
    {
        py::gil_scoped_release release;
        const ThreadBudget budget(threads);
        const float* q = queries.data();
#pragma omp parallel for schedule(dynamic, 64)
        for (std::int64_t i = 0; i < std::int64_t(m); ++i)
            kdtree::radiusSearch(tree, q + 3 * i, radius, found[i]);
    }
    if (queries.ndim() == 1) return radiusArrays(found[0]);
    py::list indices, sqDistances;
    for (const auto& neighbours : found) {
        const py::tuple arrays = radiusArrays(neighbours);
        indices.append(arrays[0]);
        sqDistances.append(arrays[1]);
    }
    return py::make_tuple(indices, sqDistances);
}

void bindPointTree(py::module_& m) {
    py::class_<kdtree::PointTree>(m, "PointTree",
                                  "A k-d tree over points for exact neighbour queries "
                                  "(sliding-midpoint splits; the tree bde-normals uses).")
        .def(py::init([](const InArray<float>& points, std::uint32_t leafSize) {
                 const std::size_t n = rowsOf3(points, "points");
                 kdtree::PointTreeOptions options;
                 options.leafSize = leafSize;
                 py::gil_scoped_release release;
                 return kdtree::buildPointTree(points.data(), n, options);
             }),
             "Builds the tree over an (N, 3) array (copied into the tree in leaf order; points "
             "with NaN or Inf are not indexed).",
             py::arg("points"), py::arg("leaf_size") = kdtree::PointTreeOptions{}.leafSize)
        .def("__len__", &kdtree::PointTree::size, "Number of indexed points.")
        .def_readonly("depth", &kdtree::PointTree::depth, "Longest root-to-leaf path (root = 1).")
        .def_property_readonly(
            "bounds",
            [](const kdtree::PointTree& t) {
                return py::make_tuple(Eigen::Vector3f(t.bounds.min()),
                                      Eigen::Vector3f(t.bounds.max()));
            },
            "(min, max) corners of the indexed points.")
        .def("knn", &knnQueries,
             "The k nearest indexed points of each query, closest first (equal distances: the "
             "point found first), as FLANN's and PCL's exact search. queries: (M, 3) or one point "
             "(3,). Returns (indices int64, squared distances float32), each (M, k) (or (k,) for "
             "one point); where fewer than k points are indexed the rest are -1 and inf.",
             py::arg("queries"), py::arg("k"), py::arg("threads") = 0)
        .def("radius", &radiusQueries,
             "Every indexed point at a distance strictly below `radius` of each query, closest "
             "first. For one point (3,): (indices int64, squared distances float32); for (M, 3): "
             "two lists of M such arrays.",
             py::arg("queries"), py::arg("radius"), py::arg("threads") = 0);
}

// A tree (kdtree::SurfelTree or SurfelBvh) with its surfels attached, and how many
// surfels it was built over.
template <typename Tree>
struct PythonSurfels {
    Tree tree;
    std::size_t surfels = 0;
};
using PythonSurfelTree = PythonSurfels<kdtree::SurfelTree>;
using PythonSurfelBvh = PythonSurfels<kdtree::SurfelBvh>;

kdtree::SurfelShape parseShape(const std::string& name) {
    if (name == "disc") return kdtree::SurfelShape::Disc;
    if (name == "sphere") return kdtree::SurfelShape::Sphere;
    throw UsageError("shape '" + name + "': expected 'disc' or 'sphere'");
}

// The view of Python's arrays that either tree is built over; `perSurfel` keeps a radii
// array alive while it is.
kdtree::SurfelView surfelView(const InArray<float>& centers,
                              const std::optional<InArray<float>>& normals, const py::object& radii,
                              const std::string& shape, std::optional<InArray<float>>& perSurfel) {
    kdtree::SurfelView view;
    view.count = rowsOf3(centers, "centers");
    view.centers = centers.data();
    view.shape = parseShape(shape);
    if (view.shape == kdtree::SurfelShape::Disc) {
        if (!normals) throw UsageError("normals: discs need an (N, 3) array of unit normals");
        checkPerPoint(*normals, view.count, 3, "normals");
        view.normals = normals->data();
    }
    if (py::isinstance<py::float_>(radii) || py::isinstance<py::int_>(radii)) {
        view.uniformRadius = py::cast<float>(radii);
    } else {
        perSurfel = py::cast<InArray<float>>(radii);
        checkPerPoint(*perSurfel, view.count, 1, "radii");
        view.radii = perSurfel->data();
    }
    return view;
}

PythonSurfelTree buildTree(const InArray<float>& centers,
                           const std::optional<InArray<float>>& normals, const py::object& radii,
                           const std::string& shape, std::uint32_t leafSize) {
    std::optional<InArray<float>> perSurfel;
    const kdtree::SurfelView view = surfelView(centers, normals, radii, shape, perSurfel);
    kdtree::SahOptions options;
    options.maxLeaf = leafSize;
    PythonSurfelTree result;
    result.surfels = view.count;
    py::gil_scoped_release release;
    result.tree = kdtree::buildSurfelTree(view, options);
    return result;
}

PythonSurfelBvh buildBvh(const InArray<float>& centers,
                         const std::optional<InArray<float>>& normals, const py::object& radii,
                         const std::string& shape) {
    std::optional<InArray<float>> perSurfel;
    const kdtree::SurfelView view = surfelView(centers, normals, radii, shape, perSurfel);
    PythonSurfelBvh result;
    result.surfels = view.count;
    py::gil_scoped_release release;
    result.tree = kdtree::buildSurfelBvh(view);
    return result;
}

// One origin for every ray (a camera), or one per ray.
const float* rayOrigins(const InArray<float>& origins, std::size_t m, std::size_t& stride) {
    const std::size_t rows = rowsOf3(origins, "origins", true);
    stride = origins.ndim() == 1 ? 0 : 3;
    if (stride && rows != m)
        throw py::value_error("origins: expected one origin (3,) or one per direction (" +
                              std::to_string(m) + ", 3), got " + shapeText(origins));
    return origins.data();
}

template <typename Tree>
py::tuple intersect(const PythonSurfels<Tree>& t, const InArray<float>& origins,
                    const InArray<float>& directions, float tMin, float tMax, int threads) {
    const std::size_t m = rowsOf3(directions, "directions");
    std::size_t stride = 0;
    const float* o = rayOrigins(origins, m, stride);
    std::vector<float> hitT(m, kInf);
    std::vector<std::int64_t> hitSurfel(m, -1);
    {
        py::gil_scoped_release release;
        const ThreadBudget budget(threads);
        const float* d = directions.data();
#pragma omp parallel for schedule(dynamic, 256)
        for (std::int64_t i = 0; i < std::int64_t(m); ++i) {
            const kdtree::Ray ray{Eigen::Vector3f(o + stride * i), Eigen::Vector3f(d + 3 * i)};
            if (const auto hit = kdtree::closestHit(t.tree, ray, tMin, tMax)) {
                hitT[i] = hit->t;
                hitSurfel[i] = hit->surfel;
            }
        }
    }
    return py::make_tuple(adoptColumn(std::move(hitT)), adoptColumn(std::move(hitSurfel)));
}

template <typename Tree>
py::array_t<bool> occluded(const PythonSurfels<Tree>& t, const InArray<float>& origins,
                           const InArray<float>& directions, float tMin, float tMax, int threads) {
    const std::size_t m = rowsOf3(directions, "directions");
    std::size_t stride = 0;
    const float* o = rayOrigins(origins, m, stride);
    py::array_t<bool> result(static_cast<py::ssize_t>(m));
    bool* out = result.mutable_data();
    py::gil_scoped_release release;
    const ThreadBudget budget(threads);
    const float* d = directions.data();
#pragma omp parallel for schedule(dynamic, 256)
    for (std::int64_t i = 0; i < std::int64_t(m); ++i) {
        const kdtree::Ray ray{Eigen::Vector3f(o + stride * i), Eigen::Vector3f(d + 3 * i)};
        out[i] = kdtree::anyHit(t.tree, ray, tMin, tMax);
    }
    return result;
}

// What both trees' statistics have in common, as a dict.
template <typename Statistics>
py::dict statisticsDict(const Statistics& s) {
    py::dict d;
    d["nodes"] = s.nodes;
    d["leaves"] = s.leaves;
    d["largest_leaf"] = s.largestLeaf;
    d["depth"] = s.depth;
    d["mean_leaf"] = s.meanLeaf;
    d["sah_cost"] = s.sahCost;
    d["bytes_per_surfel"] = s.bytesPerSurfel;
    return d;
}

// intersect and occluded, the same for both trees.
template <typename Class>
void bindRays(Class& c) {
    using T = typename Class::type;
    c.def("intersect", &intersect<decltype(T::tree)>,
          "The closest surfel hit by each ray o + t d with t in (t_min, t_max). origins: one "
          "(3,) for all rays or (M, 3); directions: (M, 3), any length (t is in units of |d|). "
          "Returns (t float32 (M,), surfel index int64 (M,)); misses are inf and -1.",
          py::arg("origins"), py::arg("directions"), py::arg("t_min") = 0.0f,
          py::arg("t_max") = kInf, py::arg("threads") = 0)
        .def("occluded", &occluded<decltype(T::tree)>,
             "Whether each ray hits any surfel with t in (t_min, t_max), stopping at the first "
             "(the shadow-ray test). Arguments as intersect; returns a bool array (M,).",
             py::arg("origins"), py::arg("directions"), py::arg("t_min") = 0.0f,
             py::arg("t_max") = kInf, py::arg("threads") = 0);
}

void bindSurfelTree(py::module_& m) {
    auto surfelTree =
        py::class_<PythonSurfelTree>(
            m, "SurfelTree",
            "The renderer's ray-casting k-d tree over surfels (SAH splits, "
            "8-byte nodes): oriented discs, two-sided, or spheres.")
            .def(
                py::init(&buildTree),
                "Builds the tree. centers: (N, 3); normals: (N, 3) unit normals (discs only); "
                "radii: one radius for all or an (N,) array; shape: 'disc' or 'sphere'; leaf_size: "
                "the scene's kd_nodes. The surfels are copied into the tree.",
                py::arg("centers"), py::arg("normals") = py::none(), py::arg("radii"),
                py::arg("shape") = "disc", py::arg("leaf_size") = 10)
            .def(
                "__len__", [](const PythonSurfelTree& t) { return t.surfels; },
                "Number of surfels it was built over.")
            .def_property_readonly(
                "statistics",
                [](const PythonSurfelTree& t) {
                    const kdtree::SahStatistics s = kdtree::statistics(t.tree, t.surfels);
                    py::dict d = statisticsDict(s);
                    d["empty_leaves"] = s.emptyLeaves;
                    return d;
                },
                "What bde-kdbuild reports: node counts, depth, mean leaf, SAH cost, bytes per "
                "surfel.");
    bindRays(surfelTree);
}

void bindSurfelBvh(py::module_& m) {
    auto bvh = py::class_<PythonSurfelBvh>(
        m, "SurfelBvh",
        "The renderer's default ray-casting tree over surfels: a 4-wide bounding volume "
        "hierarchy (binned SAH, every surfel in one leaf), faster to build than SurfelTree "
        "and faster on closed scenes of overlapping discs; the same hits.");
    bvh.def(py::init(&buildBvh),
            "Builds the hierarchy. centers: (N, 3); normals: (N, 3) unit normals (discs only); "
            "radii: one radius for all or an (N,) array; shape: 'disc' or 'sphere'. The surfels "
            "are copied into it.",
            py::arg("centers"), py::arg("normals") = py::none(), py::arg("radii"),
            py::arg("shape") = "disc")
        .def(
            "__len__", [](const PythonSurfelBvh& t) { return t.surfels; },
            "Number of surfels it was built over.")
        .def_property_readonly(
            "statistics",
            [](const PythonSurfelBvh& t) { return statisticsDict(kdtree::statistics(t.tree)); },
            "Node and leaf counts, depth, mean leaf, SAH cost, bytes per surfel.");
    bindRays(bvh);
}

}  // namespace

void bindTrees(py::module_& m) {
    bindPointTree(m);
    bindSurfelTree(m);
    bindSurfelBvh(m);
    m.def(
        "surfel_radii",
        [](const InArray<float>& points, std::size_t neighbours, float scale) {
            const std::size_t n = rowsOf3(points, "points");
            kdtree::RadiusOptions options;
            options.neighbours = neighbours;
            options.scale = scale;
            std::vector<float> radii;
            {
                py::gil_scoped_release release;
                radii = kdtree::estimateSurfelRadii(points.data(), n, options);
            }
            return adoptColumn(std::move(radii));
        },
        "Surfel radii from the spacing (the scene's surfel_radius='auto'): scale x the distance "
        "to each point's k-th nearest other point, k = neighbours. Returns an (N,) array.",
        py::arg("points"), py::arg("neighbours") = 6, py::arg("scale") = 0.6f);
}

}  // namespace bde::python
