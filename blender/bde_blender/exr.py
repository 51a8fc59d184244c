# Copyright 2026 the BDE authors
# SPDX-License-Identifier: BSD-3-Clause
"""Reading the OpenEXR files bde-render writes (and Blender's own), without bpy.

Blender's Python API loads an EXR as an image but gives Python only its first layer's
colour, and no OpenEXR module comes with Blender; the add-on needs every pass of
bde-render's output (depth, normal, albedo) and the data window of a crop. This reads
scanline files with the compressions both write (none, ZIPS, ZIP) and half, float and
uint channels, from the file layout of OpenEXR's specification ("OpenEXR File Layout":
magic and version, the header's attributes, the line offset table, the chunks; ZIP is
zlib over a predictor and a byte split). Tiled, deep and multi-part files are refused.
"""

from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass

import numpy as np

_MAGIC = 20000630
_LINES_PER_CHUNK = {0: 1, 2: 1, 3: 16}  # NO_COMPRESSION, ZIPS, ZIP
_TYPES = {0: np.dtype("<u4"), 1: np.dtype("<f2"), 2: np.dtype("<f4")}  # UINT, HALF, FLOAT


class ExrError(ValueError):
    """A file this reader cannot read, with the reason."""


@dataclass
class Exr:
    """An EXR's channels as float32 arrays of the data window, top row first; the window
    (x0, y0, x1, y1 inclusive, as the file states it) within the display window."""

    channels: dict
    data_window: tuple
    display_window: tuple

    @property
    def display_size(self) -> tuple:
        x0, y0, x1, y1 = self.display_window
        return x1 - x0 + 1, y1 - y0 + 1


def _cstring(data: bytes, at: int) -> tuple[str, int]:
    end = data.index(b"\0", at)
    return data[at:end].decode("latin-1"), end + 1


def _header(data: bytes, path: str):
    magic, version = struct.unpack_from("<ii", data, 0)
    if magic != _MAGIC:
        raise ExrError(f"{path}: not an OpenEXR file")
    if version & 0x1A00:  # the tiled, deep and multi-part bits (long names are fine)
        raise ExrError(f"{path}: tiled, deep or multi-part OpenEXR is not read here")
    at, attributes = 8, {}
    while data[at] != 0:
        name, at = _cstring(data, at)
        kind, at = _cstring(data, at)
        (size,) = struct.unpack_from("<i", data, at)
        attributes[name] = (kind, data[at + 4:at + 4 + size])
        at += 4 + size
    return attributes, at + 1


def _channel_list(raw: bytes):
    channels, at = [], 0
    while raw[at] != 0:
        name, at = _cstring(raw, at)
        pixel_type, _, _, x_sampling, y_sampling = struct.unpack_from("<iB3sii", raw, at)
        if (x_sampling, y_sampling) != (1, 1):
            raise ExrError(f"channel {name}: subsampled channels are not read here")
        channels.append((name, _TYPES[pixel_type]))
        at += 16
    return channels


def _unzip(chunk: bytes, expected: int) -> bytes:
    """ZIP and ZIPS chunks: zlib, then the predictor undone (each byte the running sum of
    differences biased by 128), then the two halves (even bytes, odd bytes) interleaved."""
    if len(chunk) == expected:  # stored raw when compressing did not pay
        return chunk
    t = np.frombuffer(zlib.decompress(chunk), dtype=np.uint8).astype(np.int64)
    t[1:] -= 128
    t = (np.cumsum(t) & 0xFF).astype(np.uint8)
    out = np.empty_like(t)
    half = (len(t) + 1) // 2
    out[0::2], out[1::2] = t[:half], t[half:]
    return out.tobytes()


def read_exr(path: str) -> Exr:
    """Every channel of a scanline OpenEXR file. Raises ExrError on what it cannot read,
    a damaged or cut-off file included."""
    with open(path, "rb") as f:
        data = f.read()
    try:
        return _read(data, path)
    except (struct.error, IndexError, KeyError, zlib.error, ValueError) as e:
        if isinstance(e, ExrError):
            raise
        raise ExrError(f"{path}: damaged or cut-off OpenEXR file ({e})") from None


def _read(data: bytes, path: str) -> Exr:
    attributes, at = _header(data, path)
    channels = _channel_list(attributes["channels"][1])
    compression = attributes["compression"][1][0]
    if compression not in _LINES_PER_CHUNK:
        raise ExrError(f"{path}: compression {compression} is not read here (none, ZIPS, ZIP are)")
    x0, y0, x1, y1 = struct.unpack("<iiii", attributes["dataWindow"][1])
    display = struct.unpack("<iiii", attributes["displayWindow"][1])
    width, height = x1 - x0 + 1, y1 - y0 + 1
    lines = _LINES_PER_CHUNK[compression]
    chunks = (height + lines - 1) // lines
    offsets = struct.unpack_from(f"<{chunks}Q", data, at)
    line_bytes = sum(t.itemsize for _, t in channels) * width
    out = {name: np.empty((height, width), dtype=np.float32) for name, _ in channels}
    for offset in offsets:
        y, size = struct.unpack_from("<ii", data, offset)
        count = min(lines, y1 - y + 1)
        raw = data[offset + 8:offset + 8 + size]
        block = _unzip(raw, count * line_bytes) if compression else raw
        if len(block) != count * line_bytes:
            raise ExrError(f"{path}: the chunk at byte {offset} holds {len(block)} bytes, "
                           f"expected {count * line_bytes}")
        at_line = 0
        for row in range(y - y0, y - y0 + count):
            for name, dtype in channels:
                n = width * dtype.itemsize
                out[name][row] = np.frombuffer(block, dtype=dtype, count=width, offset=at_line)
                at_line += n
    return Exr(out, (x0, y0, x1, y1), display)
