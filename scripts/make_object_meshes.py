#!/usr/bin/python3
"""Writes the meshes of the shipped scene objects to meshes/objects/ as OBJ (metres).

corner_block.obj: a block 40 x 40 x 40 mm with its origin at a bottom corner, not at its centroid
(at 20, 20, 20 mm): experiments/manipulation/objects/pick_mesh.yaml.

Usage: /usr/bin/python3 scripts/make_object_meshes.py [output_dir]   (default: <repo>/meshes/objects)
"""

import pathlib
import sys

SIZE_M = 0.04

# The six faces of the corners numbered by bits (x, y, z): counter-clockwise seen from outside.
BOX_FACES = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]


def corner_block():
    vertices = [((i & 1) * SIZE_M, (i >> 1 & 1) * SIZE_M, (i >> 2 & 1) * SIZE_M) for i in range(8)]
    return vertices, BOX_FACES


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
    write_obj(out_dir / "corner_block.obj", "corner_block", *corner_block())


if __name__ == "__main__":
    main()
