# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""Surfels that cover a mesh: stratified area sampling across triangles, radii from the
spacing the sampling guarantees. numpy only (no bpy), so that tests can run it anywhere.

Drawing each triangle's samples independently (floor(area x density + u) of them) is
right on average but clumps: on a finely tessellated mesh, where most triangles are
smaller than a sample's share of the area, the samples are placed like a Poisson process,
and discs of any reasonable radius leave about a tenth of the surface uncovered (the
dark specks Cycles users notice). Here the triangles are ordered along a Hilbert curve
through their corners, and one sample falls in every consecutive stretch of the curve
holding 1/density of area (systematic sampling with one random offset): every triangle
gets its expected share within one sample, and neighbouring stretches of the curve are
neighbouring patches of the surface, so the samples are stratified over the whole mesh,
not only within each triangle (the idea of halftoning along a space-filling curve, Velho
and Gomes, SIGGRAPH 1991, and of Steigleder and McCool's "Generalized stratified sampling
using the Hilbert curve", JGT 2003).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# The disc radius, in units of the spacing 1/sqrt(density), that closes the gaps between
# stratified samples: on planes tessellated finer than, as fine as and coarser than the
# samples, 1.0 leaves 0.1-0.3% uncovered, 1.2 under 0.01% (tests/blender/test_units.py).
RADIUS_PER_SPACING = 1.2


def triangle_areas(p0: np.ndarray, p1: np.ndarray, p2: np.ndarray) -> np.ndarray:
    return 0.5 * np.linalg.norm(np.cross(p1 - p0, p2 - p0), axis=1)


def _spread_table(bits: int) -> np.ndarray:
    """For every value below 2^bits, its bits moved three apart (b2 b1 b0 -> b2 0 0 b1 0 0 b0)."""
    values = np.arange(1 << bits, dtype=np.int64)
    spread = np.zeros_like(values)
    for bit in range(bits):
        spread |= ((values >> bit) & 1) << (3 * bit)
    return spread


def hilbert_index(cells: np.ndarray, bits: int) -> np.ndarray:
    """The position along the 3-D Hilbert curve of integer grid cells (N x 3, each
    coordinate in [0, 2^bits)), as int64. Skilling's transpose algorithm ("Programming
    the Hilbert curve", AIP Conf. Proc. 707, 2004), vectorised over the cells, in place
    on int32 arrays (this runs over every triangle of a mesh)."""
    x = [np.ascontiguousarray(cells[:, k], dtype=np.int32) for k in range(3)]
    swap = np.empty_like(x[0])
    q = 1 << (bits - 1)
    while q > 1:  # undo the excess work of the inverse: invert, or exchange low bits
        p = q - 1
        for i in range(3):
            low = (x[i] & q) == 0
            if i:
                np.bitwise_xor(x[0], x[i], out=swap)
                swap &= p
                swap *= low
                x[i] ^= swap
            else:
                swap[:] = 0
            # x[0] ^= p where the bit is set, else ^= the exchanged bits
            x[0] ^= np.where(low, swap, p).astype(np.int32, copy=False)
        q >>= 1
    x[1] ^= x[0]  # Gray encode
    x[2] ^= x[1]
    t = np.zeros_like(x[0])
    q = 1 << (bits - 1)
    while q > 1:
        t ^= ((x[2] & q) != 0).astype(np.int32) * (q - 1)
        q >>= 1
    for xi in x:
        xi ^= t
    spread = _spread_table(bits)  # interleave the transposed bits, x[0] highest
    return (spread[x[0]] << 2) | (spread[x[1]] << 1) | spread[x[2]]


def curve_keys(points: np.ndarray, bits: int = 10) -> np.ndarray:
    """Each point's (N x 3) position along a Hilbert curve through their bounding box
    (2^bits cells a side)."""
    if len(points) == 0:
        return np.zeros(0, dtype=np.int64)
    low, high = points.min(axis=0), points.max(axis=0)
    scale = ((1 << bits) - 1) / max(float((high - low).max()), 1e-30)
    cells = ((points - low) * np.float32(scale)).astype(np.int32)
    return hilbert_index(cells, bits)


def stratified_counts(areas: np.ndarray, density: float, offset: float) -> np.ndarray:
    """Samples per triangle (in the given order) when one falls at every 1/density of the
    running area, the first at offset/density: each triangle gets floor or ceil of its
    expected area x density, and the total is floor(total x density + offset)."""
    marks = np.floor(np.cumsum(areas, dtype=np.float64) * density + offset)
    return np.diff(marks, prepend=math.floor(offset)).astype(np.int64)


def _points_in_triangles(counts, rng):
    """counts[t] points in each triangle t, spread by the R2 low-discrepancy sequence from
    a random start per triangle (Roberts 2018: steps 1/g and 1/g^2, g the plastic number),
    warped to uniform barycentrics by the square-root map (Osada et al. 2002, eq. 1).
    Returns the triangle of each point and its barycentric weights (a, b, c)."""
    tri = np.repeat(np.arange(len(counts)), counts)
    index = (np.arange(len(tri)) - np.repeat(np.cumsum(counts) - counts, counts)).astype(np.float64)
    start = rng.random((len(counts), 2))[tri]
    g = 1.32471795724474602596
    u = np.mod(start + index[:, None] * np.array([1.0 / g, 1.0 / (g * g)]), 1.0)
    r1 = np.sqrt(u[:, 0])
    return tri, (1.0 - r1), r1 * (1.0 - u[:, 1]), r1 * u[:, 1]


@dataclass
class Samples:
    """Surfels on a mesh, float32: positions and unit normals (N x 3), radii (N), and
    colours (N x 3) where the mesh's corners had them."""

    positions: np.ndarray
    normals: np.ndarray
    radii: np.ndarray
    colors: np.ndarray | None = None


def sample_surface(vertices: np.ndarray, triangles: np.ndarray, corner_normals: np.ndarray,
                   density: float, rng: np.random.Generator,
                   corner_colors: np.ndarray | None = None) -> Samples:
    """Stratified samples of a triangle mesh with interpolated normals (and colours) and
    covering radii.

    vertices: V x 3 world positions; triangles: T x 3 vertex indices; corner_normals:
    T x 3 x 3 world normals at the corners (as Blender shades: split normals, so flat faces
    have one normal and smooth ones interpolate); corner_colors: T x 3 x 3, or None.
    density: samples per square unit; the total is area x density (within one).
    """
    # Triangles in the curve's order of their first corners: the vertices are about half
    # as many as the triangles, and a corner places a triangle on the curve as well as its
    # centroid would wherever the order matters (triangles smaller than a sample's share).
    order = np.argsort(curve_keys(vertices)[triangles[:, 0]], kind="stable")
    ordered = triangles[order]
    p0, p1, p2 = (vertices[ordered[:, k]] for k in range(3))
    counts = stratified_counts(triangle_areas(p0, p1, p2), density, float(rng.random()))
    tri, a, b, c = _points_in_triangles(counts, rng)
    a, b, c = (w.astype(np.float32)[:, None] for w in (a, b, c))
    positions = a * p0[tri] + b * p1[tri] + c * p2[tri]
    n = corner_normals[order[tri]]
    n = a * n[:, 0] + b * n[:, 1] + c * n[:, 2]
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), np.float32(1e-30))
    colors = None
    if corner_colors is not None:
        k = corner_colors[order[tri]]
        colors = (a * k[:, 0] + b * k[:, 1] + c * k[:, 2]).astype(np.float32, copy=False)
    radius = RADIUS_PER_SPACING / math.sqrt(max(density, 1e-30))
    radii = np.full(len(positions), radius, dtype=np.float32)
    return Samples(positions.astype(np.float32, copy=False), n.astype(np.float32, copy=False),
                   radii, colors)
