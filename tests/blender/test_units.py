# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""The add-on's pieces that need no scene, one case per run (support.py says how):
material mapping over Blender 3.x's and 4.x's Principled BSDF sockets (stand-in node
trees), the mesh sampling's coverage, the progress lines' reader, the PLY writer.
"""

import os
import sys
from types import SimpleNamespace

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from support import SCRATCH, TOOLS, check, run_case  # noqa: E402

from bde_blender import conversion, exr, materials, sampling, tools  # noqa: E402


# ---- stand-in node trees: only what materials.py reads

def socket(identifier, value, name=None):
    return SimpleNamespace(identifier=identifier, name=name or identifier, default_value=value,
                           is_linked=False, links=[])


def node(type_, sockets, **extra):
    return SimpleNamespace(type=type_, inputs=sockets, **extra)


def link(to_socket, from_node):
    to_socket.is_linked = True
    to_socket.links = [SimpleNamespace(from_node=from_node)]


def material_of(shader, name="m"):
    surface = socket("Surface", None)
    link(surface, shader)
    output = node("OUTPUT_MATERIAL", [surface], is_active_output=True)
    return SimpleNamespace(name=name, use_nodes=True, node_tree=SimpleNamespace(nodes=[output, shader]))


def principled_3x(base, metallic=0.0, specular=0.5, roughness=0.5, emission=(0, 0, 0, 1), strength=1.0):
    return node("BSDF_PRINCIPLED", [
        socket("Base Color", (*base, 1)), socket("Subsurface", 0.0), socket("Metallic", metallic),
        socket("Specular", specular), socket("Roughness", roughness), socket("IOR", 1.45),
        socket("Emission", emission), socket("Emission Strength", strength)])


def principled_4x(base, metallic=0.0, level=0.5, ior=1.5, roughness=0.5, emission=(1, 1, 1, 1),
                  strength=0.0):
    # 4.x's order (Metallic, Roughness, IOR first), and labels that are not the
    # identifiers, as in a translated interface: lookups must go by identifier.
    return node("BSDF_PRINCIPLED", [
        socket("Base Color", (*base, 1), "Farbe"), socket("Metallic", metallic, "Metallisch"),
        socket("Roughness", roughness, "Rauheit"), socket("IOR", ior),
        socket("Specular IOR Level", level, "Spiegelung"), socket("Emission Color", emission),
        socket("Emission Strength", strength)])


def case_materials_both_socket_sets():
    for label, shader in (("3.x", principled_3x((0.6, 0.3, 0.1))),
                          ("4.x", principled_4x((0.6, 0.3, 0.1)))):
        warnings = []
        m = materials.read_material(material_of(shader), warnings).material
        check(np.allclose(m.diffuse, (0.6, 0.3, 0.1)), f"{label}: diffuse {m.diffuse}")
        check(np.allclose(m.specular, 0.04, atol=1e-6), f"{label}: 4% at normal incidence {m.specular}")
        check(abs(m.phong - conversion.roughness_to_phong(0.5)) < 1e-9, f"{label}: phong")
        check(np.allclose(m.emission, 0) and not warnings, f"{label}: no emission, no warnings")
    # 4.x's Specular IOR Level and IOR both set F0: ((ior - 1) / (ior + 1))^2 x 2 x level.
    m = materials.read_material(material_of(principled_4x((1, 1, 1), level=1.0, ior=2.0)), []).material
    check(np.allclose(m.specular, (1 / 3) ** 2 * 2), f"4.x: F0 from IOR 2 and level 1 {m.specular}")
    # Metals: the base colour is the specular colour, in both.
    for label, shader in (("3.x", principled_3x((0.9, 0.6, 0.2), metallic=1.0)),
                          ("4.x", principled_4x((0.9, 0.6, 0.2), metallic=1.0))):
        m = materials.read_material(material_of(shader), []).material
        check(np.allclose(m.diffuse, 0) and np.allclose(m.specular, (0.9, 0.6, 0.2)),
              f"{label}: metal {m.diffuse} {m.specular}")
    # Emission: 3.x's "Emission", 4.x's "Emission Color", times the strength.
    for label, shader in (("3.x", principled_3x((0, 0, 0), emission=(1, 0.5, 0.25, 1), strength=4)),
                          ("4.x", principled_4x((0, 0, 0), emission=(1, 0.5, 0.25, 1), strength=4))):
        m = materials.read_material(material_of(shader), []).material
        check(np.allclose(m.emission, (4, 2, 1)), f"{label}: emission {m.emission}")
    # A texture on Roughness: its own value, one warning naming the socket.
    shader = principled_4x((0.5, 0.5, 0.5))
    link(shader.inputs[2], node("TEX_IMAGE", []))
    warnings = []
    materials.read_material(material_of(shader, "wood"), warnings)
    check(warnings == ["material 'wood': 'Rauheit' is driven by a node link; BDE uses its own value"],
          f"warned: {warnings}")
    # An Attribute node on Base Color: no warning, the attribute named, diffuse = 1 - metallic.
    for label, shader in (("3.x", principled_3x((0.1, 0.9, 0.1), metallic=0.25)),
                          ("4.x", principled_4x((0.1, 0.9, 0.1), metallic=0.25))):
        link(shader.inputs[0], node("ATTRIBUTE", [], attribute_name="Col", attribute_type="GEOMETRY"))
        warnings = []
        reading = materials.read_material(material_of(shader), warnings)
        check(reading.color_attribute == "Col" and np.allclose(reading.material.diffuse, 0.75)
              and not warnings, f"{label}: Attribute node {reading} {warnings}")
    # Diffuse and Emission shaders, no nodes at all, and an unknown shader.
    diffuse = node("BSDF_DIFFUSE", [socket("Color", (0.2, 0.4, 0.6, 1)), socket("Roughness", 0.0)])
    check(materials.read_material(material_of(diffuse), []).material.diffuse == (0.2, 0.4, 0.6), "Diffuse")
    emission = node("EMISSION", [socket("Color", (1, 1, 1, 1)), socket("Strength", 3.0)])
    check(materials.read_material(material_of(emission), []).material.emission == (3, 3, 3), "Emission")
    plain = SimpleNamespace(name="plain", use_nodes=False, node_tree=None, diffuse_color=(0.3, 0.2, 0.1, 1))
    check(materials.read_material(plain, []).material.diffuse == (0.3, 0.2, 0.1), "no nodes")
    check(materials.read_material(material_of(node("BSDF_GLASS", [])), []) is None, "Glass: None")


# ---- sampling

def uncovered(positions, radius, pixels=800, margin=0.05):
    """The share of a raster over [margin, 1 - margin]^2 (z = 0) no disc covers."""
    step = (1 - 2 * margin) / pixels
    reach = int(np.ceil(radius / step))
    dy, dx = np.mgrid[-reach:reach + 1, -reach:reach + 1]
    covered = np.zeros((pixels, pixels), bool)
    centres = np.floor((positions[:, :2] - margin) / step).astype(int)
    for ox, oy in zip(dx.ravel(), dy.ravel()):
        cells = centres + (ox, oy)
        pixel_centres = margin + (cells + 0.5) * step
        near = np.linalg.norm(pixel_centres - positions[:, :2], axis=1) <= radius
        ok = near & (cells >= 0).all(axis=1) & (cells < pixels).all(axis=1)
        covered[cells[ok, 1], cells[ok, 0]] = True
    return 1.0 - covered.mean()


def grid_plane(n):
    """The unit square at z = 0 as n x n quads of two triangles each, normals +z."""
    xs = np.linspace(0, 1, n + 1)
    v = np.stack(np.meshgrid(xs, xs, indexing="ij"), -1).reshape(-1, 2)
    v = np.column_stack([v, np.zeros(len(v))])
    i = (np.arange(n)[:, None] * (n + 1) + np.arange(n)[None, :]).ravel()
    t = np.concatenate([np.stack([i, i + n + 1, i + 1], 1), np.stack([i + 1, i + n + 1, i + n + 2], 1)])
    return v, t, np.tile(np.array([0, 0, 1.0]), (len(t), 3, 1))


def case_sampling_covers():
    # The Hilbert order visits every cell once, each next to the one before.
    for bits in (1, 2, 3):
        cells = np.stack(np.meshgrid(*[np.arange(1 << bits)] * 3, indexing="ij"), -1).reshape(-1, 3)
        index = sampling.hilbert_index(cells, bits)
        walk = cells[np.argsort(index)]
        check(len(np.unique(index)) == len(cells) and
              (np.abs(np.diff(walk, axis=0)).sum(axis=1) == 1).all(), f"Hilbert curve, {bits} bits")
    # Every triangle gets floor or ceil of its share; the total is area x density.
    areas = np.random.default_rng(3).random(1000) * 1e-3
    counts = sampling.stratified_counts(areas, 2000.0, 0.37)
    expected = areas * 2000.0
    check(((counts == np.floor(expected)) | (counts == np.ceil(expected))).all(), "floor or ceil each")
    check(counts.sum() == int(np.floor(areas.sum() * 2000.0 + 0.37)), "the total")
    # Coverage at the default factor, on planes finer than the samples (most triangles
    # get none), as fine and coarser: under 0.1% of the surface open (the independent
    # per-triangle draw it replaces left about 9% open at 0.9 spacing).
    density = 3000.0
    radius = sampling.RADIUS_PER_SPACING / np.sqrt(density)
    for n in (1, 20, 60, 300):
        v, t, normals = grid_plane(n)
        samples = sampling.sample_surface(v, t, normals, density, np.random.default_rng(n))
        p, nn, r = samples.positions, samples.normals, samples.radii
        open_share = uncovered(p, radius)
        check(abs(len(p) - density) <= 1 and np.allclose(r, radius) and np.allclose(nn[:, 2], 1),
              f"{n} x {n} quads: {len(p)} samples of radius {radius:.4f}")
        check(open_share < 1e-3, f"{n} x {n} quads: {open_share:.4%} of the plane open")


def case_progress_lines():
    """The reader of --progress=lines: whole lines only, fractions of the named phase,
    each phase announced once, other lines ignored."""
    seen, phases = [], []
    reader = tools._ProgressLines("rendering", seen.append, phases.append)
    text = (b"progress 0.00 reading\nprogress 1.00 reading\nbde-render: note: something\n"
            b"progress 0.00 rendering\nprogress 0.42 rendering\nprogress 1.00 rendering\n")
    for k in range(0, len(text), 7):  # cut anywhere, as a pipe may
        reader.feed(text[k:k + 7])
    check(seen == [0.0, 0.42, 1.0], f"fractions {seen}")
    check(phases == ["reading", "rendering"], f"phases {phases}")


def case_ply_round_trip():
    """write_ply's columns read back as written; a linear colour that is one of 8-bit
    sRGB's 256 levels is written as that level's byte."""
    rng = np.random.default_rng(5)
    positions, normals = rng.random((500, 3), dtype=np.float32), rng.random((500, 3), dtype=np.float32)
    radii = rng.random(500, dtype=np.float32)
    levels = conversion.srgb_to_linear(np.arange(256) / 255.0)
    index = rng.integers(0, 256, 500)
    colors = np.repeat(levels[:, None], 3, axis=1)[index]
    path = os.path.join(SCRATCH, "round.ply")
    conversion.write_ply(path, positions, normals, radii, colors)
    v = conversion.read_ply_vertices(path)
    check(np.array_equal(np.column_stack([v["x"], v["y"], v["z"]]), positions), "positions")
    check(np.array_equal(np.column_stack([v["nx"], v["ny"], v["nz"]]), normals), "normals")
    check(np.array_equal(v["radius"], radii), "radii")
    for channel in ("red", "green", "blue"):
        check(np.array_equal(v[channel], index), f"{channel}: each level's own byte")
    conversion.write_ply(path, positions)
    check(conversion.read_ply_vertices(path).dtype.names == ("x", "y", "z"), "positions only")


def case_exr_reader():
    """The add-on's OpenEXR reader on bde-render's output: the beauty bit for bit the
    PFM's, every pass there, a crop's data window in the whole frame; a damaged file is
    an error naming it."""
    import subprocess
    cloud, scene = os.path.join(SCRATCH, "plane.xyz"), os.path.join(SCRATCH, "plane.xml")
    xs = np.linspace(-1, 1, 41)
    with open(cloud, "w") as f:
        for x in xs:
            for y in xs:
                f.write(f"{x} {y} {0.3 * x * y} 0 0 1\n")
    with open(scene, "w") as f:
        f.write('<scene><camera p_x="0.2" p_y="0.1" p_z="2" d_x="0" d_y="0" d_z="0" up_x="0" '
                'up_y="1" up_z="0" angle_y="50"/><render width="40" height="30"/>'
                f'<data d_path="{cloud}"/><material diffuse="0.25 0.5 0.75"/>'
                '<light position="1 1 2" intensity="2 2 2"/></scene>')
    bde_render = os.path.join(TOOLS, "bde-render")
    run = lambda *a: subprocess.run([bde_render, scene, "-q", *a], check=True)  # noqa: E731
    run("-o", os.path.join(SCRATCH, "i.pfm"))
    run("-o", os.path.join(SCRATCH, "i.exr"), "--passes", "albedo,normal,depth")
    run("-o", os.path.join(SCRATCH, "c.exr"), "--crop", "5,7,33,21")
    pfm = conversion.read_pfm(os.path.join(SCRATCH, "i.pfm"))[::-1]
    whole = exr.read_exr(os.path.join(SCRATCH, "i.exr"))
    rgb = np.dstack([whole.channels[c] for c in "RGB"])
    check(np.array_equal(rgb, pfm) and rgb.max() > 0, "the beauty is the PFM's, bit for bit")
    check({"Z", "albedo.R", "normal.Z"} <= set(whole.channels), f"passes {sorted(whole.channels)}")
    check(np.allclose(whole.channels["albedo.B"][15, 20], 0.75), "the albedo pass")
    crop = exr.read_exr(os.path.join(SCRATCH, "c.exr"))
    check(crop.data_window == (5, 7, 32, 20) and crop.display_size == (40, 30), f"{crop.data_window}")
    check(np.array_equal(np.dstack([crop.channels[c] for c in "RGB"]), pfm[7:21, 5:33]),
          "the crop's pixels are the whole image's")
    data = open(os.path.join(SCRATCH, "i.exr"), "rb").read()
    for name, damaged in (("cut", data[: len(data) // 2]), ("not", b"P6\n" + data[4:])):
        path = os.path.join(SCRATCH, name + ".exr")
        open(path, "wb").write(damaged)
        try:
            exr.read_exr(path)
            raise AssertionError(f"{name}: expected an error")
        except exr.ExrError as e:
            check(path in str(e), f"{name}: {e}")


run_case(globals())
sys.exit(0)
