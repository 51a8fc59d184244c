// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
// The two k-d trees for Python: bde.PointTree (exact k-NN and radius queries over many
// query points at once) and bde.SurfelTree (closest-hit and any-hit ray casting of many
// rays at once), each query batch run over OpenMP threads with the GIL released, writing
// straight into the numpy arrays it returns.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bde/core/error.h"
#include "bde/core/threads.h"
#include "bde/io/file_util.h"
#include "bde/kdtree/point_tree.h"
#include "bde/kdtree/surfel_bvh.h"
#include "bde/kdtree/surfel_radius.h"
#include "bde/kdtree/surfel_tree.h"
#include "bde/kdtree/tree_file.h"

#include "arrays.h"
#include "bindings.h"
#include "progress.h"

namespace bde::python {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// query(i, scratch) for every i in [0, m), in parallel on `threads` threads with the GIL
// released, in blocks of 2^16 between which Python's signal handlers run (so Ctrl-C stops
// a long batch of queries); each thread of a block gets its own scratch().
template <class Scratch, class Query>
void queryInBlocks(std::size_t m, int threads, const Scratch& scratch, const Query& query) {
    constexpr std::size_t kBlock = std::size_t(1) << 16;
    for (std::size_t first = 0; first < m; first += kBlock) {
        const auto last = static_cast<std::int64_t>(std::min(m, first + kBlock));
        {
            py::gil_scoped_release release;
            const ThreadBudget budget(threads);
#pragma omp parallel
            {
                auto own = scratch();
#pragma omp for schedule(dynamic, 64)
                for (auto i = static_cast<std::int64_t>(first); i < last; ++i) query(i, own);
            }
        }
        checkSignals();
    }
}

// No scratch.
struct Nothing {};
constexpr auto kNoScratch = [] { return Nothing{}; };

// The k nearest of each query into rows of k (missing neighbours: index -1, distance inf).
py::tuple knnQueries(const kdtree::PointTree& tree, const InArray<float>& queries, std::size_t k,
                     int threads) {
    const std::size_t m = rowsOf3(queries, "queries", true);
    const bool single = queries.ndim() == 1;
    std::vector<std::int64_t> indices(m * k, -1);
    std::vector<float> sqDistances(m * k, kInf);
    struct Found {
        std::vector<std::uint32_t> indices;
        std::vector<float> distances;
    };
    const float* q = queries.data();
    queryInBlocks(
        m, threads,
        [k] {
            return Found{std::vector<std::uint32_t>(k), std::vector<float>(k)};
        },
        [&](std::int64_t i, Found& f) {
            const std::size_t got =
                kdtree::knnSearch(tree, q + 3 * i, k, f.indices.data(), f.distances.data());
            for (std::size_t j = 0; j < got; ++j) {
                indices[i * k + j] = f.indices[j];
                sqDistances[i * k + j] = f.distances[j];
            }
        });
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
    const float* q = queries.data();
    queryInBlocks(m, threads, kNoScratch, [&](std::int64_t i, Nothing) {
        kdtree::radiusSearch(tree, q + 3 * i, radius, found[i]);
    });
    if (queries.ndim() == 1) return radiusArrays(found[0]);
    py::list indices, sqDistances;
    for (const auto& neighbours : found) {
        const py::tuple arrays = radiusArrays(neighbours);
        indices.append(arrays[0]);
        sqDistances.append(arrays[1]);
    }
    return py::make_tuple(indices, sqDistances);
}

// A saved point tree (bde-kdbuild --points) over the points it was built over.
kdtree::PointTree loadPointTree(const std::string& path, const InArray<float>& points) {
    const std::size_t n = rowsOf3(points, "points");
    const io::FileBytes bytes = io::readFileOrStdin(path);
    kdtree::PointTreeFileInfo info;
    kdtree::PointTree tree = kdtree::decodePointTree(bytes.view(), path, info);
    kdtree::attachPoints(tree, info, points.data(), n, path);
    return tree;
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
        .def_static("load", &loadPointTree,
                    "A tree file of bde-kdbuild --points, over `points`: the (N, 3) positions it "
                    "was built over (the file records their count and hash, and bde.InputError "
                    "naming the file says when they differ).",
                    py::arg("path"), py::arg("points"))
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

SurfelShape parseShape(const std::string& name) {
    if (name == "disc") return SurfelShape::Disc;
    if (name == "sphere") return SurfelShape::Sphere;
    throw UsageError("shape '" + name + "': expected 'disc' or 'sphere'");
}

// The view of Python's arrays that either tree is built over; `perSurfel` keeps a radii
// array alive while it is.
SurfelView surfelView(const InArray<float>& centers, const std::optional<InArray<float>>& normals,
                      const py::object& radii, const std::string& shape,
                      std::optional<InArray<float>>& perSurfel) {
    SurfelView view;
    view.count = rowsOf3(centers, "centers");
    view.centers = centers.data();
    view.shape = parseShape(shape);
    if (view.shape == SurfelShape::Disc) {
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
    const SurfelView view = surfelView(centers, normals, radii, shape, perSurfel);
    kdtree::SahOptions options;
    options.maxLeaf = leafSize;
    PythonSurfelTree result;
    result.surfels = view.count;
    const PythonProgress interruptible{py::none()};
    py::gil_scoped_release release;
    result.tree = kdtree::buildSurfelTree(view, options, interruptible.phase("tree"));
    return result;
}

// A saved surfel tree (bde-kdbuild) over the surfels it was built over; radii None takes
// the file's uniform radius.
PythonSurfelTree loadTree(const std::string& path, const InArray<float>& centers,
                          const std::optional<InArray<float>>& normals, const py::object& radii) {
    const io::FileBytes bytes = io::readFileOrStdin(path);
    kdtree::TreeFileInfo info;
    PythonSurfelTree result;
    result.tree = kdtree::decodeSurfelTree(bytes.view(), path, info);
    const bool fileRadius = radii.is_none();
    if (fileRadius && !std::isfinite(info.uniformRadius))
        throw UsageError(path + ": the tree's surfels have radii of their own: give radii=");
    const py::object r = fileRadius ? py::object(py::float_(info.uniformRadius)) : radii;
    const std::string shape = info.shape == SurfelShape::Disc ? "disc" : "sphere";
    std::optional<InArray<float>> perSurfel;
    SurfelView view = surfelView(centers, normals, r, shape, perSurfel);
    // The surfels as the renderer holds them, which bde-kdbuild hashed: a radius per
    // surfel, normals normalised.
    std::vector<float> each;
    if (!view.radii) {
        each.assign(view.count, view.uniformRadius);
        view.radii = each.data();
    }
    std::vector<float> unit;
    if (view.normals) {
        unit.assign(view.normals, view.normals + 3 * view.count);
        for (std::size_t i = 0; i < view.count; ++i) {
            Eigen::Map<Eigen::Vector3f> n(&unit[3 * i]);
            n = n.normalized();
        }
        view.normals = unit.data();
    }
    kdtree::checkTreeMatches(info, view, path);
    kdtree::attachSurfels(result.tree, view);
    result.surfels = view.count;
    return result;
}

PythonSurfelBvh buildBvh(const InArray<float>& centers,
                         const std::optional<InArray<float>>& normals, const py::object& radii,
                         const std::string& shape) {
    std::optional<InArray<float>> perSurfel;
    const SurfelView view = surfelView(centers, normals, radii, shape, perSurfel);
    PythonSurfelBvh result;
    result.surfels = view.count;
    const PythonProgress interruptible{py::none()};
    py::gil_scoped_release release;
    result.tree = kdtree::buildSurfelBvh(view, {}, interruptible.phase("tree"));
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
    const float* d = directions.data();
    queryInBlocks(m, threads, kNoScratch, [&](std::int64_t i, Nothing) {
        const Ray ray{Eigen::Vector3f(o + stride * i), Eigen::Vector3f(d + 3 * i)};
        if (const auto hit = kdtree::closestHit(t.tree, ray, tMin, tMax)) {
            hitT[i] = hit->t;
            hitSurfel[i] = hit->surfel;
        }
    });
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
    const float* d = directions.data();
    queryInBlocks(m, threads, kNoScratch, [&](std::int64_t i, Nothing) {
        const Ray ray{Eigen::Vector3f(o + stride * i), Eigen::Vector3f(d + 3 * i)};
        out[i] = kdtree::anyHit(t.tree, ray, tMin, tMax);
    });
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
            .def_static("load", &loadTree,
                        "A tree file of bde-kdbuild over the surfels it was built over: centers "
                        "(N, 3) in the cloud's coordinates (origin + positions), normals (discs; "
                        "normalised here as the renderer does), radii (None: the file's one "
                        "radius). The file's shape is taken; its record of the surfels (count, "
                        "shape, hash) must match, or bde.InputError names the file.",
                        py::arg("path"), py::arg("centers"), py::arg("normals") = py::none(),
                        py::arg("radii") = py::none())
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
            const PythonProgress interruptible{py::none()};
            options.progress = interruptible.phase("radii");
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
