#!/usr/bin/python3
"""Writes the visual meshes of the aerowrench models to meshes/ as binary STL (metres).

Simple but recognisable shapes built from boxes, cylinders and spheres, each mesh in the frame of
the URDF link that shows it (so the URDF visual origin is the identity), a few hundred triangles
each. Dimensions come from scripts/model_parts.py, shared with scripts/make_urdf.py.

Usage: /usr/bin/python3 scripts/make_meshes.py [output_dir]   (default: <repo>/meshes)
"""

import math
import pathlib
import struct
import sys

import numpy as np

import model_parts as mp


class Mesh:
    def __init__(self):
        self.triangles = []  # list of 3x3 arrays, counter-clockwise seen from outside

    def add(self, triangles):
        self.triangles.extend(np.asarray(t, dtype=float) for t in triangles)
        return self

    def write_stl(self, path, name):
        header = ("aerowrench " + name).encode("ascii")[:80].ljust(80, b" ")
        with open(path, "wb") as f:
            f.write(header)
            f.write(struct.pack("<I", len(self.triangles)))
            for t in self.triangles:
                n = np.cross(t[1] - t[0], t[2] - t[0])
                norm = np.linalg.norm(n)
                n = n / norm if norm > 0 else n
                f.write(struct.pack("<12fH", *n, *t[0], *t[1], *t[2], 0))


def quad(a, b, c, d):
    return [(a, b, c), (a, c, d)]


def box(center, size, rotation=np.eye(3)):
    hx, hy, hz = (0.5 * s for s in size)
    corners = np.array([[sx * hx, sy * hy, sz * hz] for sx in (-1, 1) for sy in (-1, 1)
                        for sz in (-1, 1)])
    v = corners @ np.asarray(rotation).T + np.asarray(center)
    # corner index = 4*(x>0) + 2*(y>0) + (z>0)
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = []
    for a, b, c, d in faces:
        tris += quad(v[a], v[b], v[c], v[d])
    return tris


def frame_from_axis(axis):
    """A rotation whose z column is the unit vector `axis`."""
    z = np.asarray(axis, dtype=float)
    z = z / np.linalg.norm(z)
    helper = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def cylinder(center, radius, length, axis=(0, 0, 1), segments=16):
    r = frame_from_axis(axis)
    c = np.asarray(center, dtype=float)
    ring = [np.array([radius * math.cos(2 * math.pi * k / segments),
                      radius * math.sin(2 * math.pi * k / segments), 0.0])
            for k in range(segments)]
    bottom = [c + r @ (p - np.array([0, 0, 0.5 * length])) for p in ring]
    top = [c + r @ (p + np.array([0, 0, 0.5 * length])) for p in ring]
    cb, ct = c - r[:, 2] * 0.5 * length, c + r[:, 2] * 0.5 * length
    tris = []
    for k in range(segments):
        j = (k + 1) % segments
        tris += quad(bottom[k], bottom[j], top[j], top[k])
        tris.append((ct, top[k], top[j]))
        tris.append((cb, bottom[j], bottom[k]))
    return tris


def beam(p0, p1, section):
    p0, p1 = np.asarray(p0, dtype=float), np.asarray(p1, dtype=float)
    length = np.linalg.norm(p1 - p0)
    return box(0.5 * (p0 + p1), (section, section, length), frame_from_axis(p1 - p0))


def sphere(center, radius, stacks=6, slices=12):
    c = np.asarray(center, dtype=float)

    def point(i, j):
        theta = math.pi * i / stacks
        phi = 2 * math.pi * j / slices
        return c + radius * np.array([math.sin(theta) * math.cos(phi),
                                      math.sin(theta) * math.sin(phi), math.cos(theta)])

    tris = []
    for i in range(stacks):
        for j in range(slices):
            a, b = point(i, j), point(i + 1, j)
            cc, d = point(i + 1, j + 1), point(i, j + 1)
            if i > 0:
                tris.append((a, b, d))
            if i < stacks - 1:
                tris.append((b, cc, d))
    return tris


def servo(center, horn_axis, horn_sign=1.0):
    """An X430 servo box with its horn disc on the +horn_axis (or -) face."""
    size = mp.x430_box(horn_axis)
    axis = {"x": np.array([1.0, 0, 0]), "y": np.array([0, 1.0, 0]), "z": np.array([0, 0, 1.0])}
    a = axis[horn_axis] * horn_sign
    depth = size["xyz".index(horn_axis)]
    horn_center = np.asarray(center) + a * (0.5 * depth + 0.0015)
    return box(center, size) + cylinder(horn_center, 0.011, 0.003, a, 16)


def pelican_frame():
    m = Mesh()
    m.add(box(mp.HUB_CENTER_M, mp.HUB_SIZE_M))
    m.add(box(mp.TOP_PLATE_CENTER_M, mp.TOP_PLATE_SIZE_M))
    s = mp.ARM_BEAM_SECTION_M
    for direction in ((1, 0), (0, 1), (-1, 0), (0, -1)):
        tip = np.array([direction[0], direction[1], 0.0]) * mp.ARM_BEAM_REACH_M
        m.add(beam((0, 0, 0), tip, s))
    z0, z1 = mp.MOTOR_Z_RANGE_M
    for _, (x, y, _), _ in mp.ROTORS:
        m.add(cylinder((x, y, 0.5 * (z0 + z1)), mp.MOTOR_RADIUS_M, z1 - z0))
    for sx in (-1, 1):
        for sy in (-1, 1):
            top = (sx * mp.LEG_TOP_M, sy * mp.LEG_TOP_M, mp.HUB_BOTTOM_Z_M)
            foot = (sx * mp.LEG_FOOT_M, sy * mp.LEG_FOOT_M, mp.FOOT_Z_M)
            m.add(beam(top, foot, mp.LEG_SECTION_M))
            m.add(sphere(foot, mp.FOOT_RADIUS_M, 4, 8))
    # skids joining the feet pairwise left and right
    for sy in (-1, 1):
        m.add(beam((-mp.LEG_FOOT_M, sy * mp.LEG_FOOT_M, mp.FOOT_Z_M),
                   (mp.LEG_FOOT_M, sy * mp.LEG_FOOT_M, mp.FOOT_Z_M), 0.006))
    return m


def pelican_rotor():
    m = Mesh()
    m.add(cylinder((0, 0, 0), mp.ROTOR_RADIUS_M, 0.002, segments=32))
    m.add(cylinder((0, 0, 0.004), 0.008, 0.008, segments=12))
    m.add(box((0, 0, 0.0015), (2 * mp.ROTOR_RADIUS_M * 0.98, mp.ROTOR_BLADE_WIDTH_M, 0.001)))
    return m


def arm_mount():
    m = Mesh()
    m.add(box(mp.ARM_MOUNT_PLATE["center"], mp.ARM_MOUNT_PLATE["size"]))
    m.add(servo((0, 0, 0.5 * (mp.JOINT1_Z_M - 0.004) + 0.001), "z", -1.0))
    return m


def arm_link_1():
    m = Mesh()
    m.add(box(mp.LINK1_BRACKET["center"], mp.LINK1_BRACKET["size"]))
    m.add(servo((0, 0, mp.JOINT2_Z_M), "y", 1.0))
    return m


def arm_link_2():
    m = Mesh()
    t = mp.UPPER_ARM_TUBE
    length = t["size"][2]
    # a U-bracket: two side plates around the shoulder servo and a tube down to the elbow servo
    for sy in (-1, 1):
        m.add(box((0, sy * 0.019, -0.012), (0.024, 0.002, 0.040)))
    m.add(box((0, 0, -0.032), (0.024, 0.040, 0.004)))
    m.add(box((0, 0, -0.030 - 0.5 * (length - 0.03)), (t["size"][0], 0.016, length - 0.03)))
    m.add(servo((0, 0, -mp.UPPER_ARM_LENGTH_M), "y", 1.0))
    return m


def arm_link_3():
    m = Mesh()
    for sy in (-1, 1):
        m.add(box((0, sy * 0.019, -0.012), (0.024, 0.002, 0.040)))
    m.add(box((0, 0, -0.034), (0.024, 0.040, 0.004)))
    m.add(servo(mp.GRIPPER_SERVO_CENTER_M, "x", 1.0))
    m.add(box(mp.PALM["center"], mp.PALM["size"]))
    return m


def finger(side):
    """side = +1: left finger (moves along +y), -1: right finger: the pad with its rubber domes
    where the URDF's collision spheres are (two on the left, one on the right)."""
    m = Mesh()
    fx, fy, fz = mp.FINGER["size"]
    d, apex = mp.FINGER_DOME, mp.FINGER_DOME_APEX_M
    face = apex + mp.FINGER_PAD_RECESS_M
    m.add(box((0, side * 0.5 * (fy + face), -0.5 * fz), (fx, fy - face, fz)))
    # a rack block on top, on the outer side
    m.add(box((0, side * (fy + 0.004), -0.004), (fx, 0.008, 0.008)))
    for x in ((-d["x"], d["x"]) if side > 0 else (0.0,)):
        m.add(sphere((x, side * (apex + d["radius"]), d["z"]), d["radius"]))
    return m


def pendulum_hook():
    m = Mesh()
    m.add(box((0, 0, 0.5 * (-mp.HOOK_POSITION_M[2] - 0.007)), (0.006, 0.006,
                                                            -mp.HOOK_POSITION_M[2] - 0.007)))
    m.add(cylinder((0, 0, 0), 0.006, 0.003, (0, 1, 0), 12))
    return m


def pendulum():
    m = Mesh()
    rod_length = mp.PENDULUM_LENGTH_M - mp.PENDULUM_BOB_RADIUS_M
    m.add(cylinder((0, 0, -0.5 * rod_length), mp.PENDULUM_ROD_RADIUS_M, rod_length, segments=8))
    m.add(sphere((0, 0, -mp.PENDULUM_LENGTH_M), mp.PENDULUM_BOB_RADIUS_M, 8, 12))
    return m


MESHES = {
    "pelican_frame": pelican_frame,
    "pelican_rotor": pelican_rotor,
    "arm_mount": arm_mount,
    "arm_link_1": arm_link_1,
    "arm_link_2": arm_link_2,
    "arm_link_3": arm_link_3,
    "finger_left": lambda: finger(1.0),
    "finger_right": lambda: finger(-1.0),
    "pendulum_hook": pendulum_hook,
    "pendulum": pendulum,
}


def main():
    root = pathlib.Path(__file__).resolve().parent.parent
    out = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else root / "meshes"
    out.mkdir(parents=True, exist_ok=True)
    for name, build in MESHES.items():
        mesh = build()
        mesh.write_stl(out / f"{name}.stl", name)
        print(f"{name}.stl: {len(mesh.triangles)} triangles")


if __name__ == "__main__":
    main()
