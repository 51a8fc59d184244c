#!/usr/bin/env python3
# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""An independent LAS writer and reader for BDE's LAS tests, written from the ASPRS LAS 1.4
R15 specification with nothing but the standard library (BDE's C++ is not consulted).

  las_tool.py write OUT.las EXPECTED.txt --version 1.4 --format 7 [--points N] [--seed S]
                    [--scale S] [--offset X Y Z] [--rgb8] [--extra-bytes] [--projection]
                    [--undocumented N] [--week-time]
  las_tool.py dump IN.las

`write` writes a LAS file of pseudo-random points and, in EXPECTED.txt, what each point
holds; `dump` reads a LAS file, checks its header against its records (sizes, offsets,
counts per return, bounds), fails with a message on any violation, and prints the same
table. The table: a line of column names, then one line per point; x y z are the
coordinates (integer x scale + offset, as Python's repr of the double), red green blue
the 16-bit values as stored, scan_angle in degrees.
"""
import argparse
import random
import struct
import sys

RECORD_SIZE = [20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67]
HEADER_SIZE = {0: 227, 1: 227, 2: 227, 3: 235, 4: 375}
EXTRA_TYPES = {1: "B", 2: "b", 3: "H", 4: "h", 5: "I", 6: "i", 7: "Q", 8: "q", 9: "f", 10: "d"}


def extended(fmt):
    return fmt >= 6


def has_gps(fmt):
    return fmt not in (0, 2)


def has_rgb(fmt):
    return fmt in (2, 3, 5, 7, 8, 10)


def has_nir(fmt):
    return fmt in (8, 10)


def has_wave(fmt):
    return fmt in (4, 5, 9, 10)


def standard_columns(fmt):
    cols = ["x", "y", "z", "intensity", "return_number", "number_of_returns",
            "scan_direction_flag", "edge_of_flight_line", "classification", "synthetic",
            "key_point", "withheld"]
    if extended(fmt):
        cols += ["overlap", "scanner_channel"]
    cols += ["scan_angle", "user_data", "point_source_id"]
    if has_gps(fmt):
        cols.append("gps_time")
    if has_rgb(fmt):
        cols += ["red", "green", "blue"]
    if has_nir(fmt):
        cols.append("nir")
    return cols


# The extra bytes `write --extra-bytes` declares: (name, data type, scale or None). A
# name with a space is one that BDE reads with '_' in its place.
EXTRA_BYTES = [("Amplitude", 9, None), ("Deviation", 3, None), ("range", 6, 0.001),
               ("echo width", 10, None)]


def key(name):
    return name.replace(" ", "_")


def as_float32(v):
    return struct.unpack("<f", struct.pack("<f", v))[0]


def random_point(rng, fmt, args):
    """One point's raw record values, as a dict of column -> value."""
    ext = extended(fmt)
    p = {"X": rng.randint(-2_000_000, 2_000_000), "Y": rng.randint(-2_000_000, 2_000_000),
         "Z": rng.randint(-100_000, 100_000), "intensity": rng.randint(0, 65535)}
    top = 15 if ext else 7
    p["number_of_returns"] = rng.randint(1, top)
    p["return_number"] = rng.randint(1, p["number_of_returns"])
    for flag in ("scan_direction_flag", "edge_of_flight_line", "synthetic", "key_point",
                 "withheld"):
        p[flag] = rng.randint(0, 1)
    p["classification"] = rng.randint(0, 255 if ext else 31)
    if ext:
        p["overlap"] = rng.randint(0, 1)
        p["scanner_channel"] = rng.randint(0, 3)
        p["scan_angle_raw"] = rng.randint(-30000, 30000)
        p["scan_angle"] = p["scan_angle_raw"] * 0.006
    else:
        p["scan_angle_raw"] = rng.randint(-90, 90)
        p["scan_angle"] = p["scan_angle_raw"]
    p["user_data"] = rng.randint(0, 255)
    p["point_source_id"] = rng.randint(0, 65535)
    # Adjusted standard GPS time (about 3e8 s) with microseconds, or week seconds.
    p["gps_time"] = (rng.uniform(0, 604800) if args.week_time else
                     rng.uniform(3e8, 4e8)) if has_gps(fmt) else None
    top = 255 if args.rgb8 else 65535
    for c in ("red", "green", "blue", "nir"):
        p[c] = rng.randint(0, top)
    if args.extra_bytes:
        p["Amplitude"] = as_float32(rng.uniform(-50, 50))
        p["Deviation"] = rng.randint(0, 65535)
        p["range_raw"] = rng.randint(-2**31, 2**31 - 1)
        p["range"] = p["range_raw"] * 0.001
        p["echo_width"] = rng.uniform(0, 10)
    return p


def pack_record(p, fmt, args):
    ext = extended(fmt)
    r = struct.pack("<iiiH", p["X"], p["Y"], p["Z"], p["intensity"])
    if ext:
        r += struct.pack("<BBBBhH", p["return_number"] | p["number_of_returns"] << 4,
                         p["synthetic"] | p["key_point"] << 1 | p["withheld"] << 2 |
                         p["overlap"] << 3 | p["scanner_channel"] << 4 |
                         p["scan_direction_flag"] << 6 | p["edge_of_flight_line"] << 7,
                         p["classification"], p["user_data"], p["scan_angle_raw"],
                         p["point_source_id"])
        r += struct.pack("<d", p["gps_time"])
    else:
        r += struct.pack("<BBbBH", p["return_number"] | p["number_of_returns"] << 3 |
                         p["scan_direction_flag"] << 6 | p["edge_of_flight_line"] << 7,
                         p["classification"] | p["synthetic"] << 5 | p["key_point"] << 6 |
                         p["withheld"] << 7, p["scan_angle_raw"], p["user_data"],
                         p["point_source_id"])
        if has_gps(fmt):
            r += struct.pack("<d", p["gps_time"])
    if has_rgb(fmt):
        r += struct.pack("<HHH", p["red"], p["green"], p["blue"])
    if has_nir(fmt):
        r += struct.pack("<H", p["nir"])
    if has_wave(fmt):
        r += bytes(29)  # no waveform data: descriptor index 0
    assert len(r) == RECORD_SIZE[fmt], (fmt, len(r))
    if args.extra_bytes:
        for name, dtype, scale in EXTRA_BYTES:
            r += struct.pack("<" + EXTRA_TYPES[dtype], p[key(name) + ("_raw" if scale else "")])
    r += bytes(args.undocumented)
    return r


def vlr(user, record_id, body, description=b""):
    return (struct.pack("<H16sHH32s", 0, user, record_id, len(body), description) + body)


def extra_bytes_vlr(args):
    body = b""
    for name, dtype, scale in EXTRA_BYTES:
        options = 0x08 if scale is not None else 0
        scales = (scale or 0.0, 0.0, 0.0)
        body += struct.pack("<2sBB32s4s24s24s24s3d3d32s", b"", dtype, options,
                            name.encode(), b"", b"", b"", b"", *scales, 0.0, 0.0, 0.0,
                            b"test column")
    if args.undocumented:
        body += struct.pack("<2sBB32s4s24s24s24s3d3d32s", b"", 0, args.undocumented,
                            b"padding", b"", b"", b"", b"", 0, 0, 0, 0, 0, 0, b"")
    return vlr(b"LASF_Spec", 4, body, b"Extra Bytes")


def write(args):
    major, minor = (int(v) for v in args.version.split("."))
    fmt = args.format
    rng = random.Random(args.seed)
    points = [random_point(rng, fmt, args) for _ in range(args.points)]
    vlrs = b""
    count_vlrs = 0
    if args.projection:  # a GeoKeyDirectory: the coordinate system BDE does not keep
        vlrs += vlr(b"LASF_Projection", 34735, struct.pack("<8H", 1, 1, 0, 1, 3072, 0, 1, 32633))
        count_vlrs += 1
    if args.extra_bytes or args.undocumented:
        vlrs += extra_bytes_vlr(args)
        count_vlrs += 1
    header_size = HEADER_SIZE[minor]
    extra = sum(struct.calcsize(EXTRA_TYPES[t]) for _, t, _ in EXTRA_BYTES) if args.extra_bytes else 0
    record_length = RECORD_SIZE[fmt] + extra + args.undocumented
    scale = [args.scale] * 3
    offset = args.offset
    coords = [[p[a] * scale[k] + offset[k] for k, a in enumerate("XYZ")] for p in points]
    by_return = [0] * 15
    for p in points:
        by_return[p["return_number"] - 1] += 1
    lo = [min((c[k] for c in coords), default=0) for k in range(3)]
    hi = [max((c[k] for c in coords), default=0) for k in range(3)]
    legacy = 0 if extended(fmt) else len(points)
    h = struct.pack("<4sHHIHH8sBB32s32sHHHIIBHI5I", b"LASF", 0, 1 if not args.week_time else 0,
                    0, 0, 0, b"", major, minor, b"las_tool.py", b"las_tool.py (BDE tests)", 1,
                    2026, header_size, header_size + len(vlrs), count_vlrs, fmt, record_length,
                    legacy, *([0] * 5 if extended(fmt) else by_return[:5]))
    h += struct.pack("<12d", *scale, *offset, hi[0], lo[0], hi[1], lo[1], hi[2], lo[2])
    if minor >= 3:
        h += struct.pack("<Q", 0)
    if minor >= 4:
        h += struct.pack("<QIQ15Q", 0, 0, len(points), *by_return)
    assert len(h) == header_size
    with open(args.out, "wb") as f:
        f.write(h + vlrs)
        for p in points:
            f.write(pack_record(p, fmt, args))
    with open(args.expected, "w") as f:
        cols = standard_columns(fmt) + ([key(n) for n, _, _ in EXTRA_BYTES]
                                        if args.extra_bytes else [])
        f.write(" ".join(cols) + "\n")
        for p, c in zip(points, coords):
            f.write(" ".join(row(p, c, fmt, cols)) + "\n")


def row(p, coords, fmt, cols):
    return [repr(coords["xyz".index(c)]) if c in "xyz" else repr(p[c]) for c in cols]


def fail(message):
    sys.exit("las_tool.py dump: " + message)


def dump(path):
    data = open(path, "rb").read()
    if data[:4] != b"LASF":
        fail("no LASF signature")
    major, minor = data[24], data[25]
    header_size, offset, nvlr, fmt, record_length, legacy = struct.unpack_from("<HIIBHI", data, 94)
    legacy_by_return = struct.unpack_from("<5I", data, 111)
    if (major, minor) not in ((1, 2), (1, 3), (1, 4)) or header_size != HEADER_SIZE[minor]:
        fail(f"version {major}.{minor} with a header of {header_size} bytes")
    if extended(fmt) and minor < 4:
        fail(f"point format {fmt} needs LAS 1.4")
    scale = struct.unpack_from("<3d", data, 131)
    off = struct.unpack_from("<3d", data, 155)
    bounds = struct.unpack_from("<6d", data, 179)
    count = legacy
    if minor >= 4:
        count = struct.unpack_from("<Q", data, 247)[0]
        by_return = list(struct.unpack_from("<15Q", data, 255))
        if extended(fmt) and (legacy != 0 or any(legacy_by_return)):
            fail("formats 6-10 must leave the legacy counts 0")
    else:
        by_return = list(legacy_by_return) + [0] * 10
    pos, extra = header_size, []
    for _ in range(nvlr):
        _, user, rid, length, _ = struct.unpack_from("<H16sHH32s", data, pos)
        body = data[pos + 54:pos + 54 + length]
        if user.rstrip(b"\0") == b"LASF_Spec" and rid == 4:
            for d in range(0, length, 192):
                dtype, options, name = struct.unpack_from("<BB32s", body, d + 2)
                sc = struct.unpack_from("<d", body, d + 112)[0] if options & 8 else 1.0
                sh = struct.unpack_from("<d", body, d + 136)[0] if options & 16 else 0.0
                extra.append((key(name.rstrip(b"\0").decode()), dtype, sc, sh))
        pos += 54 + length
    if pos != offset:
        fail(f"the records end at byte {pos}, the points start at {offset}")
    size = RECORD_SIZE[fmt] + sum(struct.calcsize(EXTRA_TYPES[t]) for _, t, _, _ in extra)
    if size != record_length:
        fail(f"records of {record_length} bytes, the format and extra bytes make {size}")
    if len(data) != offset + count * record_length:
        fail(f"{len(data)} bytes, expected {offset + count * record_length} for {count} points")
    cols = standard_columns(fmt) + [e[0] for e in extra]
    print(" ".join(cols))
    seen = [0] * 15
    lo, hi = [float("inf")] * 3, [float("-inf")] * 3
    for i in range(count):
        r = data[offset + i * record_length:offset + (i + 1) * record_length]
        p, coords = unpack_record(r, fmt, extra, scale, off)
        for k in range(3):
            lo[k], hi[k] = min(lo[k], coords[k]), max(hi[k], coords[k])
        if p["return_number"] >= 1:
            seen[p["return_number"] - 1] += 1
        print(" ".join(row(p, coords, fmt, cols)))
    if minor < 4:  # LAS 1.0-1.3 count returns 1-5 only
        seen = seen[:5] + [0] * 10
    if seen != by_return:
        fail(f"points by return {by_return}, the records have {seen}")
    if count and (list(bounds) != [hi[0], lo[0], hi[1], lo[1], hi[2], lo[2]]):
        fail(f"bounds {bounds}, the records span {lo} to {hi}")


def unpack_record(r, fmt, extra, scale, off):
    X, Y, Z, intensity = struct.unpack_from("<iiiH", r, 0)
    p = {"intensity": intensity}
    if extended(fmt):
        ret, flags, cls, user, angle, source, gps = struct.unpack_from("<BBBBhHd", r, 14)
        p.update(return_number=ret & 15, number_of_returns=ret >> 4, synthetic=flags & 1,
                 key_point=flags >> 1 & 1, withheld=flags >> 2 & 1, overlap=flags >> 3 & 1,
                 scanner_channel=flags >> 4 & 3, scan_direction_flag=flags >> 6 & 1,
                 edge_of_flight_line=flags >> 7, classification=cls, user_data=user,
                 scan_angle=angle * 0.006, point_source_id=source, gps_time=gps)
    else:
        ret, cls, angle, user, source = struct.unpack_from("<BBbBH", r, 14)
        p.update(return_number=ret & 7, number_of_returns=ret >> 3 & 7,
                 scan_direction_flag=ret >> 6 & 1, edge_of_flight_line=ret >> 7,
                 classification=cls & 31, synthetic=cls >> 5 & 1, key_point=cls >> 6 & 1,
                 withheld=cls >> 7, scan_angle=angle, user_data=user, point_source_id=source)
        if has_gps(fmt):
            p["gps_time"] = struct.unpack_from("<d", r, 20)[0]
    if has_rgb(fmt):
        at = 30 if extended(fmt) else (20 if fmt == 2 else 28)
        p["red"], p["green"], p["blue"] = struct.unpack_from("<3H", r, at)
    if has_nir(fmt):
        p["nir"] = struct.unpack_from("<H", r, 36)[0]
    at = RECORD_SIZE[fmt]
    for name, dtype, sc, sh in extra:
        raw = struct.unpack_from("<" + EXTRA_TYPES[dtype], r, at)[0]
        p[name] = raw * sc + sh if (sc, sh) != (1.0, 0.0) else raw
        at += struct.calcsize(EXTRA_TYPES[dtype])
    coords = [v * scale[k] + off[k] for k, v in enumerate((X, Y, Z))]
    return p, coords


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    w = sub.add_parser("write")
    w.add_argument("out")
    w.add_argument("expected")
    w.add_argument("--version", default="1.4")
    w.add_argument("--format", type=int, default=6)
    w.add_argument("--points", type=int, default=100)
    w.add_argument("--seed", type=int, default=1)
    w.add_argument("--scale", type=float, default=0.001)
    w.add_argument("--offset", type=float, nargs=3, default=[500000.0, 4000000.0, 0.0])
    w.add_argument("--rgb8", action="store_true", help="colours of 0-255 (8-bit writers)")
    w.add_argument("--extra-bytes", action="store_true")
    w.add_argument("--undocumented", type=int, default=0, help="bytes of data type 0")
    w.add_argument("--projection", action="store_true")
    w.add_argument("--week-time", action="store_true", help="GPS week time, not adjusted")
    d = sub.add_parser("dump")
    d.add_argument("path")
    args = parser.parse_args()
    if args.command == "write":
        write(args)
    else:
        dump(args.path)


if __name__ == "__main__":
    main()
