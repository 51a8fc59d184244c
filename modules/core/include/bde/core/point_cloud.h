// Copyright 2026 the BDE authors
// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// bde::PointCloud: a cloud as a structure of flat arrays (positions, optional normals,
// colours, radii, curvature, intensity, object index), its objects and sensor viewpoint.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "bde/core/object.h"
#include "bde/core/sensor.h"

namespace bde {

/// The grid a file stored the coordinates on: coordinate = offset + integer x scale per
/// axis (LAS's scale factors and offsets). Kept so that writing LAS again gives back the
/// file's own integers, not a requantised approximation. scale 0: no grid.
struct CoordinateGrid {
    Eigen::Vector3d scale = Eigen::Vector3d::Zero();
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    bool empty() const { return scale.isZero(0); }
};

/// A per-point scalar that BDE does not interpret (a PLY "confidence", a LAS gps_time),
/// carried through conversions so that no data is lost. Values are stored as float, except
/// a file's double columns (PCD `F 8`, PLY `double`, LAS gps_time), which stay double so
/// that a time stamp keeps its microseconds: then `isDouble` and `doubles` holds them.
struct ExtraField {
    std::string name;
    std::vector<float> values;         ///< one per point, unless isDouble (then empty)
    std::vector<double> doubles = {};  ///< one per point when isDouble (else empty)
    bool isDouble = false;

    /// Value of point i, whichever the storage.
    double value(std::size_t i) const { return isDouble ? doubles[i] : values[i]; }
    /// Number of values stored.
    std::size_t size() const { return isDouble ? doubles.size() : values.size(); }
};

/// A point cloud as one array per attribute (Open3D's rule: an optional array is either
/// empty or full length). Only validate() enforces anything; algorithms take the arrays.
struct PointCloud {
    std::vector<float> positions;            ///< 3N, x y z packed, relative to `origin`
    std::vector<float> normals;              ///< 3N or empty; unit length (NaN = unknown)
    std::vector<std::uint8_t> colors;        ///< 3N or empty; 8-bit sRGB r g b
    std::vector<float> radii;                ///< N or empty; surfel radius, cloud units
    std::vector<float> curvature;            ///< N or empty; PCL's surface variation
    std::vector<float> intensity;            ///< N or empty; scanner return intensity
    std::vector<std::uint32_t> objectIndex;  ///< N or empty; index into objects
    std::vector<ExtraField> extras;          ///< other per-point scalars, each N long

    /// Cloud coordinates = origin + position. Files with double coordinates (georeferenced
    /// scans) keep their precision this way: positions stay small floats.
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    /// The coordinates' grid in the file they came from (LAS), if any.
    CoordinateGrid grid;
    std::vector<CloudObject> objects;  ///< empty: the cloud is one unnamed object
    Viewpoint viewpoint;
    /// Organized layout (rows of a range image): width * height == size(); height 1 means
    /// unorganized.
    std::uint32_t width = 0, height = 1;
    /// The depth camera's pinhole when the cloud was read as an organized grid that one
    /// explains (PinholeFit); kept when invalid points are dropped and the grid with them,
    /// so that a first look can still be the sensor's.
    std::optional<Pinhole> pinhole;

    std::size_t size() const { return positions.size() / 3; }
    bool empty() const { return positions.empty(); }
    bool hasNormals() const { return !normals.empty(); }
    bool hasColors() const { return !colors.empty(); }
    bool hasRadii() const { return !radii.empty(); }
    bool hasCurvature() const { return !curvature.empty(); }
    bool hasIntensity() const { return !intensity.empty(); }
    bool hasObjectIndex() const { return !objectIndex.empty(); }
    bool isOrganized() const { return height > 1; }

    /// Position of point i as an Eigen view (no copy).
    Eigen::Map<const Eigen::Vector3f> position(std::size_t i) const {
        return Eigen::Map<const Eigen::Vector3f>(positions.data() + 3 * i);
    }
    /// All positions as a 3 x N matrix view.
    Eigen::Map<const Eigen::Matrix3Xf> positionMatrix() const {
        return {positions.data(), 3, static_cast<Eigen::Index>(size())};
    }

    /// Fits the cloud's pinhole (PinholeFit) if it is organized; nullopt otherwise.
    std::optional<Pinhole> fitPinhole() const;
    /// Resizes every present attribute to n points (new entries zero).
    void resize(std::size_t n);
    /// Throws InternalError if an optional array has the wrong length, an object index is
    /// out of range or width x height disagrees with size(). Finiteness is not required
    /// (see countInvalid).
    void validate() const;
    /// Names of the present fields, in file order: "x y z nx ny nz rgb ...".
    std::vector<std::string> fieldNames() const;
    /// Bounding box of the finite positions (empty box if none).
    Eigen::AlignedBox3f bounds() const;
};

/// True when point i has a non-finite coordinate (NaN or Inf), as organized scans do.
bool isInvalidPoint(const PointCloud& cloud, std::size_t i);
/// Number of points with a non-finite coordinate.
std::size_t countInvalid(const PointCloud& cloud);
/// Adds the points of `cloud` to `fit` as the grid's points `firstIndex` on (a chunk of a
/// streamed grid, or the whole with 0), in cloud coordinates (origin + position).
void addToPinholeFit(const PointCloud& cloud, std::size_t firstIndex, PinholeFit& fit);
/// Removes points with a non-finite coordinate from every attribute, keeping the order;
/// the cloud becomes unorganized if any was removed. Returns the number removed.
std::size_t removeInvalidPoints(PointCloud& cloud);

/// The points `which` of `cloud` (in that order, repeats allowed) with every attribute,
/// and the cloud's origin, grid, objects, viewpoint and pinhole; unorganized.
PointCloud selectPoints(const PointCloud& cloud, const std::vector<std::size_t>& which);

/// Overwrites point j of `to` with every attribute of point i of `from`, which must have
/// the same fields (the callers check; see fieldNames).
void copyPoint(const PointCloud& from, std::size_t i, PointCloud& to, std::size_t j);

/// Appends every per-point array of `from` to `to`, whose arrays must be those of `from`
/// (an array `from` lacks, such as an object index a reader sets itself, is the caller's
/// to fill; extra fields in the same order). `to` becomes unorganized; its origin, grid,
/// objects and viewpoint stay: the caller knows that `from`'s points share them.
void appendPoints(PointCloud& to, const PointCloud& from);

/// Packs 8-bit r g b into a float as PCL's "rgb" field does (0x00RRGGBB read as float).
float packRgbFloat(std::uint8_t r, std::uint8_t g, std::uint8_t b);
/// Inverse of packRgbFloat.
void unpackRgbFloat(float packed, std::uint8_t& r, std::uint8_t& g, std::uint8_t& b);

}  // namespace bde
