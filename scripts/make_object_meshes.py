#!/usr/bin/python3
"""Writes the meshes of the shipped scene objects to meshes/objects/ as OBJ (metres).

hex_prism.obj: a hexagonal prism 40 mm across its flats (the flats face +y and -y, where the
fingers of pelican_arm.urdf press) and 40 mm tall, with its origin at the centre of its bottom
face, not at its centroid (20 mm above): experiments/manipulation/objects/pick_mesh.yaml.

Usage: /usr/bin/python3 scripts/make_object_meshes.py [output_dir]   (default: <repo>/meshes/objects)
"""

import math
import pathlib
import sys

ACROSS_FLATS_M = 0.04
HEIGHT_M = 0.04


def hex_prism():
    r = ACROSS_FLATS_M / 2 / math.sin(math.pi / 3)  # corner radius; corners at 0, 60, ... deg
    corners = [(r * math.cos(k * math.pi / 3), r * math.sin(k * math.pi / 3)) for k in range(6)]
    vertices = [(x, y, 0.0) for x, y in corners] + [(x, y, HEIGHT_M) for x, y in corners]
    faces = [[5, 4, 3, 2, 1, 0], [6, 7, 8, 9, 10, 11]]  # bottom, top: counter-clockwise outside
    faces += [[k, (k + 1) % 6, 6 + (k + 1) % 6, 6 + k] for k in range(6)]
    return vertices, faces


def write_obj(path, name, vertices, faces):
    with open(path, "w", encoding="ascii") as out:
        out.write(f"# aerowrench {name} (scripts/make_object_meshes.py), metres\n")
        for x, y, z in vertices:
            out.write(f"v {x:.9f} {y:.9f} {z:.9f}\n")
        for f in faces:
            out.write("f " + " ".join(str(i + 1) for i in f) + "\n")


def main():
    root = pathlib.Path(__file__).resolve().parent.parent
    out_dir = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else root / "meshes" / "objects"
    out_dir.mkdir(parents=True, exist_ok=True)
    write_obj(out_dir / "hex_prism.obj", "hex_prism", *hex_prism())


if __name__ == "__main__":
    main()
