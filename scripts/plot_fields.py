#!/usr/bin/python3
"""Fields of a 2D `fe2dem macro` output step (deal.II VTU, e.g. solution_0100.pvtu) as a PNG:
one panel per field, each cell coloured by its value on the mesh deformed by the displacement.

usage: /usr/bin/python3 scripts/plot_fields.py DIR/solution_NNNN.pvtu [--fields F ...]
           [--deformation SCALE] [--title TEXT] [--output FILE.png]
A .pvtu names its pieces (one per rank); a single .vtu piece is read as it is. Fields are the
VTU's point-data names (strain_yy, damage, coordination, kc, ...: `--fields list` prints them).
Reads deal.II's binary VTU (zlib-compressed, base64) with the standard library and numpy only.
"""
import argparse
import base64
import os
import struct
import xml.etree.ElementTree as ET
import zlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import PolyCollection

TYPES = {"Float32": np.float32, "Float64": np.float64, "Int32": np.int32, "Int64": np.int64,
         "UInt8": np.uint8, "UInt32": np.uint32}


def decode(array, compressed):
    """The values of one binary DataArray: a UInt32 block header, then the (zlib) blocks."""
    text = "".join(array.text.split()).encode()
    dtype = TYPES[array.get("type")]
    if not compressed:
        raw = base64.b64decode(text)
        size = struct.unpack("<I", raw[:4])[0]
        return np.frombuffer(raw[4:4 + size], dtype=dtype)
    blocks = struct.unpack("<I", base64.b64decode(text[:8])[:4])[0]
    header_bytes = 4 * (3 + blocks)
    header_chars = 4 * ((header_bytes + 2) // 3)
    header = struct.unpack(f"<{3 + blocks}I", base64.b64decode(text[:header_chars])[:header_bytes])
    data = base64.b64decode(text[header_chars:])
    out, at = [], 0
    for size in header[3:]:
        out.append(zlib.decompress(data[at:at + size]))
        at += size
    return np.frombuffer(b"".join(out), dtype=dtype)


def read_piece(path):
    root = ET.parse(path).getroot()
    compressed = root.get("compressor") is not None
    piece = root.find("UnstructuredGrid/Piece")
    points = decode(piece.find("Points/DataArray"), compressed).reshape(-1, 3)
    cells = {a.get("Name"): decode(a, compressed) for a in piece.find("Cells")}
    fields = {}
    for a in piece.find("PointData"):
        values = decode(a, compressed)
        components = int(a.get("NumberOfComponents", "1"))
        fields[a.get("Name")] = values.reshape(-1, components) if components > 1 else values
    offsets = cells["offsets"]
    starts = np.concatenate(([0], offsets[:-1]))
    polygons = [cells["connectivity"][s:e] for s, e in zip(starts, offsets)]
    return points, polygons, fields


def read_step(path):
    if not path.endswith(".pvtu"):
        return [read_piece(path)]
    folder = os.path.dirname(path)
    root = ET.parse(path).getroot()
    return [read_piece(os.path.join(folder, p.get("Source")))
            for p in root.iter("Piece")]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("step")
    parser.add_argument("--fields", nargs="+", default=["strain_yy", "damage", "coordination"])
    parser.add_argument("--deformation", type=float, default=1.0,
                        help="displacement magnification of the drawn mesh (0: undeformed)")
    parser.add_argument("--title", default="")
    parser.add_argument("--output", default="fields.png")
    args = parser.parse_args()
    pieces = read_step(args.step)
    names = list(pieces[0][2])
    if args.fields == ["list"]:
        print(" ".join(n for n in names if n != "displacement"))
        return
    for f in args.fields:
        if f not in names:
            raise SystemExit(f"{args.step}: no field '{f}'; fields are {', '.join(names)}")

    polygons, values = [], {f: [] for f in args.fields}
    for points, cells, fields in pieces:
        xy = points[:, :2] + args.deformation * fields["displacement"][:, :2]
        for cell in cells:
            polygons.append(xy[cell])
            for f in args.fields:
                values[f].append(float(np.mean(fields[f][cell])))  # cell averages: constant
    everything = np.concatenate(polygons)
    span = everything.max(axis=0) - everything.min(axis=0)
    width = 2.2 + 2.6 * len(args.fields) * span[0] / max(span[1], 1e-300)
    fig, axes = plt.subplots(1, len(args.fields), figsize=(max(width, 3.5 * len(args.fields)), 5.2))
    axes = np.atleast_1d(axes)
    for ax, f in zip(axes, args.fields):
        collection = PolyCollection(polygons, array=np.array(values[f]), cmap="viridis",
                                    edgecolors="face", linewidths=0.2)
        ax.add_collection(collection)
        ax.autoscale_view()
        ax.set_aspect("equal")
        ax.set_title(f.replace("_", " "))
        ax.set_xticks([])
        ax.set_yticks([])
        fig.colorbar(collection, ax=ax, shrink=0.8)
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    fig.savefig(args.output, dpi=150)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
