#!/usr/bin/python3
"""Writes three example vehicles, beside the Pelican, to urdf/:

  x_quad_arm   an X quadrotor (PX4 rotor order) with a two-joint pitch arm and a rigid probe
  hexa_arm     an X6 hexacopter with a yaw + three-pitch arm and a two-finger gripper
  small_quad   a Crazyflie-class quadrotor written the way gym-pybullet-drones' cf2x.urdf is

each as <name>.urdf and its vehicle file <name>.yaml (src/sim/model/vehicle_config.hpp).

The numbers are in this file, each with where it comes from: a datasheet, a public file, or an
own estimate. Every inertial is computed from solids of stated mass (model_parts helpers); the
battery height of the two larger vehicles is solved so that the bare vehicle (everything but the
arm) has its centre of mass at the base_link origin, the controller's reference point. The
small quad's base carries cf2x's published mass and inertia, its props are massless (cf2x).

The script reads back what it wrote and exits non-zero when the total mass, the centre of mass,
an inertia (positive definite, triangle inequality), the lowest collision point it states in the
file, or the clearance between links that may collide (at zero joint positions and at the arm's
home pose) is not as designed. --check compares the files in urdf/ with what it would write.

Usage: /usr/bin/python3 scripts/make_vehicles.py [--check] [output_dir]   (default: <repo>/urdf)
"""

import math
import pathlib
import sys
import xml.etree.ElementTree as ET

import numpy as np

import model_parts as mp
from make_urdf import fmt as fmt_exact


def fmt(x):
    """make_urdf's 15-digit format, with the rounding residue of rotations (|x| < 1e-15) as 0."""
    return fmt_exact(0.0 if abs(x) < 1e-15 else x)


def vec(v):
    return " ".join(fmt(float(c)) for c in v)

G_MPS2 = 9.80665  # standard gravity, as the simulation world (src/sim/world/world_settings.hpp)
AIR_KGPM3 = 1.225  # ISA sea-level air density
RPM = 2.0 * math.pi / 60.0  # rad/s per rpm


# ---------------------------------------------------------------------------------------------
# Solids, links, joints
# ---------------------------------------------------------------------------------------------
def rpy_matrix(rpy):
    r, p, y = rpy
    rx = np.array([[1, 0, 0], [0, math.cos(r), -math.sin(r)], [0, math.sin(r), math.cos(r)]])
    ry = np.array([[math.cos(p), 0, math.sin(p)], [0, 1, 0], [-math.sin(p), 0, math.cos(p)]])
    rz = np.array([[math.cos(y), -math.sin(y), 0], [math.sin(y), math.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def axis_rotation(axis, angle):
    a = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)


class Solid:
    """A box (size), cylinder (radius, length along its z) or sphere (radius) of stated mass,
    centred at `center` of its link frame and turned by `rpy`. mass 0: a collision shape only.
    collide=False: part of the inertial and the visual, not of the collision geometry."""

    def __init__(self, label, mass, shape, dims, center, rpy=(0.0, 0.0, 0.0), collide=True,
                 material="carbon"):
        self.label, self.mass, self.shape = label, float(mass), shape
        self.dims = tuple(float(d) for d in (dims if isinstance(dims, (tuple, list)) else [dims]))
        self.center = np.asarray(center, dtype=float)
        self.rpy = tuple(float(a) for a in rpy)
        self.collide, self.material = collide, material

    def rotation(self):
        return rpy_matrix(self.rpy)

    def part(self):
        if self.shape == "box":
            local = mp.box_inertia(self.mass, self.dims)
        elif self.shape == "cylinder":
            local = mp.cylinder_z_inertia(self.mass, self.dims[0], self.dims[1])
        else:
            local = mp.sphere_inertia(self.mass, self.dims[0])
        r = self.rotation()
        return mp.Part(self.label, self.mass, self.center, r @ local @ r.T)

    def geometry_xml(self):
        if self.shape == "box":
            return f"<box size=\"{vec(self.dims)}\"/>"
        if self.shape == "cylinder":
            return f"<cylinder radius=\"{fmt(self.dims[0])}\" length=\"{fmt(self.dims[1])}\"/>"
        return f"<sphere radius=\"{fmt(self.dims[0])}\"/>"


def box_solid(label, mass, size, center, **kw):
    return Solid(label, mass, "box", size, center, **kw)


def servo_solid(label, mass, center, horn_axis, material="servo"):
    """An X430 servo (ROBOTIS: 28.5 x 46.5 x 34 mm) with its horn axis along x, y or z."""
    return box_solid(label, mass, mp.x430_box(horn_axis), center, material=material)


class Link:
    def __init__(self, name, comment, solids):
        self.name, self.comment, self.solids = name, comment, solids

    def inertial(self):
        """(mass, centre of mass, inertia about it) of the massive solids; None without any."""
        massive = [s.part() for s in self.solids if s.mass > 0]
        if not massive:
            return None
        return mp.combine(massive)


class Joint:
    def __init__(self, name, kind, parent, child, xyz=(0, 0, 0), axis=None, limit=None,
                 comment=None):
        self.name, self.kind, self.parent, self.child = name, kind, parent, child
        self.xyz = np.asarray(xyz, dtype=float)
        self.axis = None if axis is None else np.asarray(axis, dtype=float)
        self.limit, self.comment = limit, comment


MATERIALS = {
    "carbon": "0.15 0.15 0.17 1", "rotor": "0.55 0.75 0.95 0.6", "servo": "0.08 0.08 0.08 1",
    "aluminium": "0.75 0.76 0.78 1", "rubber": "0.85 0.45 0.1 1", "battery": "0.2 0.35 0.7 1",
}


def inertial_xml(inertial, indent="    "):
    mass, com, i = inertial
    return (f"{indent}<inertial>\n"
            f"{indent}  <origin xyz=\"{vec(com)}\" rpy=\"0 0 0\"/>\n"
            f"{indent}  <mass value=\"{fmt(mass)}\"/>\n"
            f"{indent}  <inertia ixx=\"{fmt(i[0, 0])}\" ixy=\"{fmt(i[0, 1])}\" "
            f"ixz=\"{fmt(i[0, 2])}\" iyy=\"{fmt(i[1, 1])}\" iyz=\"{fmt(i[1, 2])}\" "
            f"izz=\"{fmt(i[2, 2])}\"/>\n"
            f"{indent}</inertial>\n")


def shape_xml(tag, solid, material=None):
    text = (f"    <{tag}>\n"
            f"      <origin xyz=\"{vec(solid.center)}\" rpy=\"{vec(solid.rpy)}\"/>\n"
            f"      <geometry>{solid.geometry_xml()}</geometry>\n")
    if material:
        text += f"      <material name=\"{material}\"/>\n"
    return text + f"    </{tag}>\n"


def link_xml(link):
    inertial = link.inertial()
    text = f"  <!-- {link.comment} -->\n  <link name=\"{link.name}\">\n"
    if inertial is not None:
        text += inertial_xml(inertial)
    text += "".join(shape_xml("visual", s, s.material) for s in link.solids if s.mass > 0)
    text += "".join(shape_xml("collision", s) for s in link.solids if s.collide)
    return text + "  </link>\n"


def joint_xml(j):
    text = f"  <!-- {j.comment} -->\n" if j.comment else ""
    text += (f"  <joint name=\"{j.name}\" type=\"{j.kind}\">\n"
             f"    <parent link=\"{j.parent}\"/>\n    <child link=\"{j.child}\"/>\n"
             f"    <origin xyz=\"{vec(j.xyz)}\" rpy=\"0 0 0\"/>\n")
    if j.axis is not None:
        text += f"    <axis xyz=\"{vec(j.axis)}\"/>\n"
    if j.limit is not None:
        lo, hi, effort, velocity = j.limit
        text += (f"    <limit lower=\"{fmt(lo)}\" upper=\"{fmt(hi)}\" effort=\"{fmt(effort)}\" "
                 f"velocity=\"{fmt(velocity)}\"/>\n")
    return text + "  </joint>\n"


def robot_xml(name, header_lines, links, joints):
    text = "<?xml version=\"1.0\"?>\n"
    text += "".join(f"<!-- {line} -->\n" for line in header_lines)
    text += f"<robot name=\"{name}\">\n"
    text += "".join(f"  <material name=\"{m}\"><color rgba=\"{c}\"/></material>\n"
                    for m, c in MATERIALS.items())
    by_child = {j.child: j for j in joints}
    for link in links:
        text += link_xml(link)
        if link.name in by_child:
            text += joint_xml(by_child[link.name])
    return text + "</robot>\n"


# ---------------------------------------------------------------------------------------------
# Shared parts of the two larger vehicles
# ---------------------------------------------------------------------------------------------
XL430 = (mp.XL430_STALL_NM, mp.XL430_NO_LOAD_RADPS)  # 11.1 V figures, ROBOTIS e-Manual
XM430 = (mp.XM430_STALL_NM, mp.XM430_NO_LOAD_RADPS)

# A 2212-size 920 KV outrunner (the motor class of DJI's F450/F550 kits): about 56 g, 28 mm
# diameter (own estimate from vendor listings). Mounted on top of the frame arm.
MOTOR_MASS_KG = 0.056
MOTOR_RADIUS_M = 0.014
MOTOR_HEIGHT_M = 0.024
FRAME_ARM_SECTION_M = (0.018, 0.014)  # width x height of a frame arm (own design)
MOTOR_CENTER_Z_M = 0.5 * FRAME_ARM_SECTION_M[1] + 0.5 * MOTOR_HEIGHT_M  # on the arm's top face
ROTOR_Z_M = 0.035  # propeller plane above the arm plane (own design: motor top + prop hub)


def static_rotor_constants(ct, cp, diameter_m):
    """Static-thrust coefficients in SI: thrust = k w², torque = c w², w in rad/s, from the
    propeller coefficients C_T, C_P: T = C_T rho n² D⁴, Q = C_P/(2 pi) rho n² D⁵, n in rev/s."""
    n2_per_w2 = 1.0 / (2.0 * math.pi) ** 2
    k = ct * AIR_KGPM3 * diameter_m ** 4 * n2_per_w2
    c = cp / (2.0 * math.pi) * AIR_KGPM3 * diameter_m ** 5 * n2_per_w2
    return k, c


def frame_arm_solid(angle, r_inner, r_outer, mass):
    r_mid = 0.5 * (r_inner + r_outer)
    size = (r_outer - r_inner, *FRAME_ARM_SECTION_M)
    return box_solid("frame arm (estimate)", mass, size,
                     (r_mid * math.cos(angle), r_mid * math.sin(angle), 0.0), rpy=(0, 0, angle))


def motor_solid(x, y):
    return Solid("2212 920 KV motor (estimate from vendor listings)", MOTOR_MASS_KG, "cylinder",
                 (MOTOR_RADIUS_M, MOTOR_HEIGHT_M), (x, y, MOTOR_CENTER_Z_M), material="servo")


def budget(solids):
    """'label m kg' per kind of solid, with the count when there are several, in order."""
    kinds = {}
    for s in solids:
        kinds.setdefault((s.label, s.mass), []).append(s)
    return "; ".join((f"{len(v)} x " if len(v) > 1 else "") + f"{label} {fmt(m)} kg"
                     for (label, m), v in kinds.items())


def battery_z_for_com_at_origin(solids, battery_mass):
    """Height of the battery centre that puts the bare vehicle's centre of mass at z = 0."""
    moment = sum(s.mass * s.center[2] for s in solids)
    return -moment / battery_mass


def rotor_link(name, position, spin, prop_mass, prop_radius, source):
    blade = box_solid("propeller", prop_mass, (2 * prop_radius, 0.02, 0.005), (0, 0, 0),
                      collide=False, material="rotor")
    disc = Solid("rotor disc", 0.0, "cylinder", (prop_radius, 0.004), (0, 0, 0))
    comment = (f"{name}: propeller ({source}), spins {spin} seen from above. Link z = thrust "
               "direction, origin = rotor hub (the thrust point); the disc collides")
    return Link(name, comment, [blade, disc]), Joint(f"{name}_joint", "fixed", "base_link", name,
                                                     position)


# ---------------------------------------------------------------------------------------------
# 1. x_quad_arm: X quadrotor, PX4 order, two-joint pitch arm with a probe
# ---------------------------------------------------------------------------------------------
class XQuad:
    NAME = "x_quad_arm"
    ARM_LENGTH_M = 0.20  # hub centre to motor axis: a 400 mm motor-to-motor diagonal (own design)
    PROP_RADIUS_M = 0.12  # 9.4 x 5 in propellers (DJI 9450 class)
    PROP_MASS_KG = 0.013  # own estimate for a 9.4 in plastic propeller
    # PX4 "Quadrotor X" geometry: 1 front-right ccw, 2 back-left ccw, 3 front-left cw,
    # 4 back-right cw (spins seen from above).
    ROTORS = [("rotor_1", 1, -1, "ccw"), ("rotor_2", -1, 1, "ccw"), ("rotor_3", 1, 1, "cw"),
              ("rotor_4", -1, -1, "cw")]
    STACK = dict(mass=0.42, size=(0.11, 0.11, 0.048), center=(0, 0, -0.015))
    FRAME_ARM_MASS_KG = 0.04
    FRAME_ARM_R_M = (0.055, 0.215)
    BATTERY = dict(mass=0.30, size=(0.135, 0.043, 0.026))
    LEG_XY_M = 0.085  # legs hang from the frame arms at r = 0.12 m
    LEG = dict(mass=0.02, section=0.008)
    FOOT = dict(mass=0.003, radius=0.01, z=-0.20)  # lowest point of the gear: z = -0.21

    # Propellers (own estimate): C_T = 0.10, C_P = 0.045, the static coefficients of a 9-10 in
    # two-blade propeller (the range of the UIUC propeller database); D = 0.24 m.
    CT, CP = 0.10, 0.045
    MAX_RPM = 8500.0  # own estimate: 920 KV x 11.1 V = 10212 rpm unloaded, ~83 % under a 9.4 in
    CURVE_RPM = [2000, 3000, 4000, 5000, 6000, 7000, 8000, 8500]

    MOUNT_Z_M = -0.039  # arm mount plate under the stack
    SHOULDER_IN_MOUNT_M = (0.0, 0.0, -0.030)  # the shoulder servo's horn axis
    UPPER_ARM_M = 0.13  # shoulder to elbow
    FOREARM_TO_FLANGE_M = 0.12  # elbow to the end-effector flange
    PROBE_BALL = dict(mass=0.008, radius=0.012, center=(0, 0, -0.02))  # in end_effector
    PROBE_HOLDER = dict(mass=0.004, size=(0.016, 0.016, 0.010), center=(0, 0, -0.005))
    LIMITS = {"arm_joint_1": (-1.75, 1.75), "arm_joint_2": (-2.4, 2.4)}
    HOME = [1.57, -2.4]  # upper arm back, forearm folded forward under the body

    def __init__(self):
        a = self.ARM_LENGTH_M / math.sqrt(2.0)
        self.rotor_positions = [(sx * a, sy * a, ROTOR_Z_M) for _, sx, sy, _ in self.ROTORS]
        solids = [box_solid("centre stack: plates, flight controller, 4 ESCs, receiver, GPS "
                            "(estimate)", self.STACK["mass"], self.STACK["size"],
                            self.STACK["center"])]
        for _, sx, sy, _ in self.ROTORS:
            angle = math.atan2(sy, sx)
            solids.append(frame_arm_solid(angle, *self.FRAME_ARM_R_M, self.FRAME_ARM_MASS_KG))
            solids.append(motor_solid(sx * a, sy * a))
        leg_top = -0.5 * FRAME_ARM_SECTION_M[1]
        leg_length = leg_top - self.FOOT["z"]
        for sx in (-1, 1):
            for sy in (-1, 1):
                x, y = sx * self.LEG_XY_M, sy * self.LEG_XY_M
                s = self.LEG["section"]
                solids.append(box_solid("leg (estimate)", self.LEG["mass"], (s, s, leg_length),
                                        (x, y, leg_top - 0.5 * leg_length)))
                solids.append(Solid("rubber foot (estimate)", self.FOOT["mass"], "sphere",
                                    self.FOOT["radius"], (x, y, self.FOOT["z"]),
                                    material="rubber"))
        props = sum(self.PROP_MASS_KG * p[2] for p in self.rotor_positions)
        z_b = battery_z_for_com_at_origin(solids, self.BATTERY["mass"]) - props / \
            self.BATTERY["mass"]
        solids.append(box_solid("3S 3000-4000 mAh LiPo (estimate)", self.BATTERY["mass"],
                                self.BATTERY["size"], (0, 0, z_b), material="battery"))
        self.battery_z = z_b
        self.base_solids = solids
        self.k, self.c = static_rotor_constants(self.CT, self.CP, 2 * self.PROP_RADIUS_M)

    def links_and_joints(self):
        base = Link("base_link",
                    "X frame: centre stack, four arms at 45 deg, four 2212 motors, four legs "
                    "with feet, the battery on the top plate. Origin = centre of mass of the bare "
                    "vehicle (this link and the rotors): the battery height "
                    f"{fmt(round(self.battery_z, 6))} m is solved for it. The arm plane is z = 0. "
                    f"Solids: {budget(self.base_solids)}",
                    self.base_solids)
        links, joints = [base], []
        for (name, _, _, spin), p in zip(self.ROTORS, self.rotor_positions):
            link, joint = rotor_link(name, p, spin, self.PROP_MASS_KG, self.PROP_RADIUS_M,
                                     "9.4 x 5 in, 13 g, own estimate")
            links.append(link)
            joints.append(joint)
        plate = box_solid("mount plate", 0.012, (0.05, 0.05, 0.004), (0, 0, -0.002))
        shoulder_servo = servo_solid("XL430-W250 (shoulder)", mp.XL430_MASS_KG,
                                     self.SHOULDER_IN_MOUNT_M, "y")
        links.append(Link("arm_mount", "mount plate (12 g, estimate) and the shoulder's "
                          "XL430-W250 (57.2 g, ROBOTIS e-Manual), fixed under the stack",
                          [plate, shoulder_servo]))
        joints.append(Joint("arm_mount_joint", "fixed", "base_link", "arm_mount",
                            (0, 0, self.MOUNT_Z_M)))
        l1 = self.UPPER_ARM_M
        tube = box_solid("upper-arm bracket and tube", 0.015, (0.012, 0.020, l1 - 0.046),
                         (0, 0, -0.5 * l1), material="aluminium")
        elbow_servo = servo_solid("XL430-W250 (elbow)", mp.XL430_MASS_KG, (0, 0, -l1), "y")
        links.append(Link("arm_link_1", "upper arm: bracket and tube (15 g, estimate) and the "
                          "elbow's XL430-W250 (57.2 g)", [tube, elbow_servo]))
        joints.append(Joint(
            "arm_joint_1", "revolute", "arm_mount", "arm_link_1", self.SHOULDER_IN_MOUNT_M,
            (0, 1, 0), (*self.LIMITS["arm_joint_1"], *XL430),
            comment="shoulder pitch about the body y axis (+ swings the arm backwards), "
                    "XL430-W250 at 11.1 V: stall 1.4 N m, no-load 57 rpm = 5.97 rad/s"))
        l2 = self.FOREARM_TO_FLANGE_M
        forearm = box_solid("forearm tube", 0.012, (0.012, 0.016, l2 - 0.025),
                            (0, 0, -0.025 - 0.5 * (l2 - 0.025)), material="aluminium")
        links.append(Link("arm_link_2", "forearm tube (12 g, estimate)", [forearm]))
        joints.append(Joint(
            "arm_joint_2", "revolute", "arm_link_1", "arm_link_2", (0, 0, -l1), (0, 1, 0),
            (*self.LIMITS["arm_joint_2"], *XL430),
            comment="elbow pitch, XL430-W250 at 11.1 V"))
        ball = Solid("rubber ball", self.PROBE_BALL["mass"], "sphere", self.PROBE_BALL["radius"],
                     self.PROBE_BALL["center"], material="rubber")
        holder = box_solid("ball holder", self.PROBE_HOLDER["mass"], self.PROBE_HOLDER["size"],
                           self.PROBE_HOLDER["center"], material="aluminium")
        links.append(Link("end_effector", "rigid probe on the forearm's flange: an aluminium "
                          "holder (4 g) and a 24 mm rubber ball (8 g), own estimates; the tool "
                          "point is the ball's centre", [holder, ball]))
        joints.append(Joint("end_effector_joint", "fixed", "arm_link_2", "end_effector",
                            (0, 0, -l2)))
        return links, joints

    def arm_mass(self):
        return (0.012 + mp.XL430_MASS_KG + 0.015 + mp.XL430_MASS_KG + 0.012
                + self.PROBE_BALL["mass"] + self.PROBE_HOLDER["mass"])

    def curve(self):
        rpm = self.CURVE_RPM
        thrust = [round(self.k * (n * RPM) ** 2, 2) for n in rpm]
        torque = [round(self.c * (n * RPM) ** 2, 4) for n in rpm]
        return rpm, thrust, torque

    def yaml(self, title, mass):
        rpm, thrust, torque = self.curve()
        hover = math.sqrt(mass * G_MPS2 / 4 / self.k) / RPM
        ttw = 4 * self.k * (self.MAX_RPM * RPM) ** 2 / (mass * G_MPS2)
        rows = "\n".join(f"  - {{link: {n}, spin: {s}}}" for n, _, _, s in self.ROTORS)
        lst = lambda v: "[" + ", ".join(fmt(x) for x in v) + "]"
        return f"""# Actuators of urdf/{self.NAME}.urdf: {title}
# Generated by scripts/make_vehicles.py; read by sim::load_vehicle_config (src/sim/model/vehicle_config.hpp).
model: {self.NAME}.urdf
rotor_defaults:
  # Static thrust and torque of a 2212 920 KV motor with a 9.4 x 5 in propeller on 3S, as a
  # datasheet table. Own estimate: C_T = {self.CT}, C_P = {self.CP} (9-10 in two-blade propellers,
  # UIUC propeller database range), D = {fmt(2 * self.PROP_RADIUS_M)} m, air 1.225 kg/m^3, rounded to
  # 0.01 N and 0.1 mN m. Replace it with your test-stand table; it is fitted by k w^2.
  thrust_curve:
    speed_rpm: {lst(rpm)}
    thrust_N: {lst(thrust)}
  torque_curve:
    speed_rpm: {lst(rpm)}
    torque_Nm: {lst(torque)}
  min_speed_rpm: 0.0           # ESC without idle (motor stop)
  max_speed_rpm: {fmt(self.MAX_RPM)}        # own estimate: 920 KV x 11.1 V = 10212 rpm unloaded, ~83 % loaded
  time_constant_up_s: 0.025    # own estimate for a 2212 motor with a 9-10 in propeller
  time_constant_down_s: 0.04   # own estimate: spin-down is unpowered braking, slower
# Hover at {fmt(round(mass, 4))} kg: {hover:.0f} rpm per rotor; thrust/weight at max_speed {ttw:.2f}.
rotors:  # PX4 Quadrotor X order; spin seen from above
{rows}
# Servos (as urdf/pelican_arm.yaml): tau = clamp(kp (q* - q) - kd qdot) within the DC-motor
# envelope of effort_limit (stall torque at 11.1 V, ROBOTIS e-Manual) and velocity_limit (no-load
# speed at 11.1 V), SI units. Gains are own choices: ~35 rad/s (shoulder) and ~55 rad/s (elbow)
# closed-loop bandwidth on the hanging arm, near critical damping.
servos:
  - {{joint: arm_joint_1, kp: 3.0, kd: 0.15, effort_limit: {fmt(XL430[0])}, velocity_limit: {fmt(XL430[1])}}}  # XL430-W250
  - {{joint: arm_joint_2, kp: 1.0, kd: 0.03, effort_limit: {fmt(XL430[0])}, velocity_limit: {fmt(XL430[1])}}}  # XL430-W250
# The arm: shoulder pitch and elbow pitch in the body x-z plane; the tool point is the centre of
# the probe's rubber ball, 0.02 m below the end effector's flange. home folds the arm under the
# body, above the feet (for landing).
arms:
  - name: arm
    joints: [arm_joint_1, arm_joint_2]
    tool_link: end_effector
    tool_point_m: {lst(self.PROBE_BALL["center"])}
    home: {lst(self.HOME)}
"""


# ---------------------------------------------------------------------------------------------
# 2. hexa_arm: X6 hexacopter, yaw + three pitch joints and a two-finger gripper
# ---------------------------------------------------------------------------------------------
class Hexa:
    NAME = "hexa_arm"
    ARM_LENGTH_M = 0.275  # F550 class: 550 mm motor-to-motor diagonal (DJI F550 kit)
    PROP_RADIUS_M = 0.127  # 10 x 4.5 in propellers
    PROP_MASS_KG = 0.014  # own estimate for a 10 in plastic propeller
    # rotor_k at 30 + 60 (k - 1) degrees counter-clockwise from +x (1 front-left, 2 left,
    # 3 back-left, 4 back-right, 5 right, 6 front-right), spins alternating ccw, cw, ...
    ROTORS = [(f"rotor_{k}", math.radians(30 + 60 * (k - 1)), "ccw" if k % 2 else "cw")
              for k in range(1, 7)]
    STACK = dict(mass=0.42, size=(0.16, 0.16, 0.05), center=(0, 0, -0.016))
    FRAME_ARM_MASS_KG = 0.045
    FRAME_ARM_R_M = (0.075, 0.29)
    BATTERY = dict(mass=0.36, size=(0.155, 0.048, 0.03))
    LEG_R_M = 0.15  # legs under the frame arms at 30, 150, 210, 330 deg
    LEG = dict(mass=0.03, section=0.010)
    FOOT = dict(mass=0.004, radius=0.012, z=-0.26)  # lowest point of the gear: z = -0.272

    # Own estimate: C_T = 0.11, C_P = 0.045 for 10 x 4.5 in (UIUC database range), D = 0.254 m.
    CT, CP = 0.11, 0.045
    MAX_RADPS = 785.0  # own estimate: 7500 rpm, ~73 % of 920 KV x 11.1 V under a 10 in prop

    MOUNT_Z_M = -0.041  # under the stack
    JOINT1_IN_MOUNT_M = (0, 0, -0.040)  # below the plate and the yaw servo
    JOINT2_IN_LINK1_M = (0, 0, -0.030)  # the shoulder XM430's horn axis
    UPPER_ARM_M = 0.12  # shoulder to elbow
    FOREARM_M = 0.10  # elbow to wrist
    GRIPPER_SERVO_CENTER_M = (0, 0, -0.05025)  # in arm_link_4
    PALM = dict(mass=0.012, size=(0.030, 0.080, 0.006), center=(0, 0, -0.0675))
    FINGER_JOINT_Z_M = -0.0705  # palm underside, in arm_link_4
    FINGER = dict(mass=0.010, size=(0.020, 0.006, 0.035))  # pad: 20 mm wide, 35 mm long
    # Rubber domes on the pads' inner faces, the only points that touch a held object: two on
    # the left finger, 14 mm apart along x, one on the right finger midway between them, all at
    # one height. Two flat pads pressed on a box leave the rigid contact solver free to put each
    # pad's whole force on one corner of its contact patch; when both land on the same corner
    # nothing holds the box from turning about the pinch axis and it pivots out of the grip as it
    # lifts off the table (experiments/vehicles/hexa_pick_and_place.yaml with flat 20 x 35 mm
    # pads: 8 of 144 lifts, six box positions within 2 mm x 5 to 50 solver iterations x approach
    # height +-2 mm x two arm speeds, moved 0.6-3.3 cm in the palm). With the domes the right
    # finger's force always acts 7 mm from the left finger's, wherever the solver puts the
    # left's, so friction holds the box against turning (the same 144: at most 2 mm).
    DOME = dict(mass=0.0002, radius=0.003, z=-0.025, x=0.007)  # 6 mm silicone domes (estimate)
    PAD_RECESS_M = 0.002  # the domes stand 2 mm proud of the pad's face
    # the tool point: between the domes, 25 mm below the palm, so that with the domes at a 4 cm
    # box's mid-height the palm clears its top by 5 mm
    TOOL_POINT_M = (0.0, 0.0, FINGER_JOINT_Z_M + DOME["z"])
    FINGER_STROKE_M = 0.03
    LIMITS = {"arm_joint_1": (-math.pi, math.pi), "arm_joint_2": (-1.75, 1.75),
              "arm_joint_3": (-2.6, 2.6), "arm_joint_4": (-2.0, 2.0)}
    HOME = [0.0, 1.57, -2.6, -0.54]  # folded under the body, gripper pointing forward

    def __init__(self):
        a = self.ARM_LENGTH_M
        self.rotor_positions = [(a * math.cos(t), a * math.sin(t), ROTOR_Z_M)
                                for _, t, _ in self.ROTORS]
        solids = [box_solid("centre stack: plates, flight controller, 6 ESCs, PDB, GPS, receiver "
                            "(estimate)",
                            self.STACK["mass"], self.STACK["size"], self.STACK["center"])]
        for (_, t, _), p in zip(self.ROTORS, self.rotor_positions):
            solids.append(frame_arm_solid(t, *self.FRAME_ARM_R_M, self.FRAME_ARM_MASS_KG))
            solids.append(motor_solid(p[0], p[1]))
        leg_top = -0.5 * FRAME_ARM_SECTION_M[1]
        leg_length = leg_top - self.FOOT["z"]
        for deg in (30, 150, 210, 330):
            x, y = self.LEG_R_M * math.cos(math.radians(deg)), \
                self.LEG_R_M * math.sin(math.radians(deg))
            s = self.LEG["section"]
            solids.append(box_solid("leg (estimate)", self.LEG["mass"], (s, s, leg_length),
                                    (x, y, leg_top - 0.5 * leg_length)))
            solids.append(Solid("rubber foot (estimate)", self.FOOT["mass"], "sphere",
                                self.FOOT["radius"], (x, y, self.FOOT["z"]), material="rubber"))
        props = sum(self.PROP_MASS_KG * p[2] for p in self.rotor_positions)
        z_b = battery_z_for_com_at_origin(solids, self.BATTERY["mass"]) - props / \
            self.BATTERY["mass"]
        solids.append(box_solid("3S 4500 mAh LiPo (estimate)", self.BATTERY["mass"],
                                self.BATTERY["size"],
                                (0, 0, z_b), material="battery"))
        self.battery_z = z_b
        self.base_solids = solids
        self.k, self.c = static_rotor_constants(self.CT, self.CP, 2 * self.PROP_RADIUS_M)
        self.k, self.c = float(f"{self.k:.3g}"), float(f"{self.c:.3g}")  # as written in the YAML

    def links_and_joints(self):
        base = Link("base_link",
                    "X6 frame: centre stack, six arms at 30 + 60 k deg, six 2212 motors, four legs "
                    "with feet, the battery on a top plate. Origin = centre of mass of the bare "
                    "vehicle (this link and the rotors): the battery height "
                    f"{fmt(round(self.battery_z, 6))} m is solved for it. The arm plane is z = 0. "
                    f"Solids: {budget(self.base_solids)}",
                    self.base_solids)
        links, joints = [base], []
        for (name, _, spin), p in zip(self.ROTORS, self.rotor_positions):
            link, joint = rotor_link(name, p, spin, self.PROP_MASS_KG, self.PROP_RADIUS_M,
                                     "10 x 4.5 in, 14 g, own estimate")
            links.append(link)
            joints.append(joint)
        links.append(Link("arm_mount", "mount plate (15 g, estimate) and the yaw XL430-W250 "
                          "(57.2 g, ROBOTIS e-Manual), fixed under the stack",
                          [box_solid("mount plate", 0.015, (0.06, 0.06, 0.004), (0, 0, -0.002)),
                           servo_solid("XL430-W250 (yaw)", mp.XL430_MASS_KG, (0, 0, -0.021),
                                       "z")]))
        joints.append(Joint("arm_mount_joint", "fixed", "base_link", "arm_mount",
                            (0, 0, self.MOUNT_Z_M)))
        links.append(Link("arm_link_1", "yaw bracket (12 g, estimate) carrying the shoulder's "
                          "XM430-W350 (82 g, ROBOTIS e-Manual)",
                          [box_solid("yaw bracket", 0.012, (0.032, 0.040, 0.006),
                                     (0, 0, -0.003), material="aluminium"),
                           servo_solid("XM430-W350 (shoulder)", mp.XM430_MASS_KG,
                                       self.JOINT2_IN_LINK1_M, "y")]))
        joints.append(Joint("arm_joint_1", "revolute", "arm_mount", "arm_link_1",
                            self.JOINT1_IN_MOUNT_M, (0, 0, 1),
                            (*self.LIMITS["arm_joint_1"], *XL430),
                            comment="arm yaw, XL430-W250 at 11.1 V: stall 1.4 N m, no-load 57 rpm "
                                    "= 5.97 rad/s"))
        l2, l3 = self.UPPER_ARM_M, self.FOREARM_M
        links.append(Link("arm_link_2", "upper arm: bracket and tube (18 g, estimate) and the "
                          "elbow's XM430-W350 (82 g)",
                          [box_solid("upper-arm tube", 0.018, (0.012, 0.036, l2 - 0.046),
                                     (0, 0, -0.5 * l2), material="aluminium"),
                           servo_solid("XM430-W350 (elbow)", mp.XM430_MASS_KG, (0, 0, -l2),
                                       "y")]))
        joints.append(Joint("arm_joint_2", "revolute", "arm_link_1", "arm_link_2",
                            self.JOINT2_IN_LINK1_M, (0, 1, 0),
                            (*self.LIMITS["arm_joint_2"], *XM430),
                            comment="shoulder pitch (+ swings the arm backwards), XM430-W350 at "
                                    "11.1 V: stall 3.8 N m, no-load 43 rpm = 4.50 rad/s"))
        links.append(Link("arm_link_3", "forearm: tube (12 g, estimate) and the wrist's "
                          "XL430-W250 (57.2 g)",
                          [box_solid("forearm tube", 0.012, (0.012, 0.030, l3 - 0.046),
                                     (0, 0, -0.5 * l3), material="aluminium"),
                           servo_solid("XL430-W250 (wrist)", mp.XL430_MASS_KG, (0, 0, -l3),
                                       "y")]))
        joints.append(Joint("arm_joint_3", "revolute", "arm_link_2", "arm_link_3", (0, 0, -l2),
                            (0, 1, 0), (*self.LIMITS["arm_joint_3"], *XM430),
                            comment="elbow pitch, XM430-W350 at 11.1 V"))
        links.append(Link("arm_link_4", "gripper: wrist bracket (8 g, estimate), the gripper's "
                          "XL430-W250 (57.2 g) and the palm with the rack guides (12 g, estimate)",
                          [box_solid("wrist bracket", 0.008, (0.020, 0.030, 0.012),
                                     (0, 0, -0.030), material="aluminium"),
                           servo_solid("XL430-W250 (gripper)", mp.XL430_MASS_KG,
                                       self.GRIPPER_SERVO_CENTER_M, "x"),
                           box_solid("palm", self.PALM["mass"], self.PALM["size"],
                                     self.PALM["center"], material="aluminium")]))
        joints.append(Joint("arm_joint_4", "revolute", "arm_link_3", "arm_link_4", (0, 0, -l3),
                            (0, 1, 0), (*self.LIMITS["arm_joint_4"], *XL430),
                            comment="wrist pitch, XL430-W250 at 11.1 V"))
        fx, fy, fz = self.FINGER["size"]
        finger_limit = (0.0, self.FINGER_STROKE_M, mp.FINGER_STALL_N, mp.FINGER_NO_LOAD_MPS)
        d, r = self.DOME, self.DOME["radius"]
        apex = 0.001  # closed, the domes' apexes sit 1 mm from the middle: 2 mm apart
        for side, name, dome_x in ((1.0, "finger_left", (-d["x"], d["x"])),
                                   (-1.0, "finger_right", (0.0,))):
            face = apex + self.PAD_RECESS_M
            pad = box_solid("finger and pad", self.FINGER["mass"], self.FINGER["size"],
                            (0, side * (face + 0.5 * fy), -0.5 * fz), material="rubber")
            domes = [Solid("dome", d["mass"], "sphere", r, (x, side * (apex + r), d["z"]),
                           material="rubber") for x in dome_x]
            where = (f"two, at x = -{d['x'] * 1000:g} and +{d['x'] * 1000:g} mm"
                     if len(dome_x) == 2 else "one, at x = 0")
            links.append(Link(name, f"{name.replace('_', ' ')}: finger, rack and a rubber pad "
                              f"{fx * 1000:.0f} x {fz * 1000:.0f} mm (10 g, estimate) with "
                              f"{2 * r * 1000:.0f} mm domes ({d['mass'] * 1000:g} g each, "
                              f"estimate): {where}, {-d['z'] * 1000:.0f} mm below the palm, "
                              f"standing {self.PAD_RECESS_M * 1000:.0f} mm proud of the pad; "
                              f"their apexes {apex * 1000:.0f} mm from the middle when closed",
                              [pad] + domes))
            joints.append(Joint(
                f"{name}_joint", "prismatic", "arm_link_4", name, (0, 0, self.FINGER_JOINT_Z_M),
                (0, side, 0), finger_limit,
                comment=f"{name}: 0 = closed .. {fmt(self.FINGER_STROKE_M)} m open. One "
                        "XL430-W250 drives both racks through a 20 mm pinion (as pelican_arm): "
                        f"per finger {fmt(mp.FINGER_STALL_N)} N at stall, "
                        f"{mp.FINGER_NO_LOAD_MPS:.4f} m/s unloaded. Each finger is its own "
                        "servo joint (no mimic)."))
        return links, joints

    def arm_mass(self):
        return (0.015 + mp.XL430_MASS_KG + 0.012 + mp.XM430_MASS_KG + 0.018 + mp.XM430_MASS_KG
                + 0.012 + mp.XL430_MASS_KG + 0.008 + mp.XL430_MASS_KG + self.PALM["mass"]
                + 2 * self.FINGER["mass"] + 3 * self.DOME["mass"])

    def yaml(self, title, mass):
        n = len(self.ROTORS)
        hover = math.sqrt(mass * G_MPS2 / n / self.k)
        ttw = n * self.k * self.MAX_RADPS ** 2 / (mass * G_MPS2)
        rows = "\n".join(f"  - {{link: {name}, spin: {s}}}  # at {math.degrees(t):.0f} deg"
                         for name, t, s in self.ROTORS)
        lst = lambda v: "[" + ", ".join(fmt(x) for x in v) + "]"
        xl, xm, fv = XL430, XM430, mp.FINGER_NO_LOAD_MPS
        return f"""# Actuators of urdf/{self.NAME}.urdf: {title}
# Generated by scripts/make_vehicles.py; read by sim::load_vehicle_config (src/sim/model/vehicle_config.hpp).
model: {self.NAME}.urdf
rotor_defaults:
  # 2212 920 KV motors with 10 x 4.5 in propellers on 3S. Own estimate from the static propeller
  # coefficients C_T = {self.CT}, C_P = {self.CP} (UIUC propeller database range), D = 0.254 m,
  # air 1.225 kg/m^3: k = C_T rho D^4 / (2 pi)^2, c = C_P rho D^5 / (2 pi)^3.
  thrust_coeff_Ns2: {fmt(self.k)}
  drag_coeff_Nms2: {fmt(self.c)}
  min_speed_radps: 0.0          # ESC without idle (motor stop)
  max_speed_radps: {fmt(self.MAX_RADPS)}        # own estimate: 7500 rpm, ~73 % of 920 KV x 11.1 V under a 10 in propeller
  time_constant_up_s: 0.03      # own estimate for a 2212 motor with a 10 in propeller
  time_constant_down_s: 0.045   # own estimate: spin-down is unpowered braking, slower
# Hover at {fmt(round(mass, 4))} kg: {hover:.1f} rad/s per rotor; thrust/weight at max_speed {ttw:.2f}.
rotors:  # rotor_k at 30 + 60 (k - 1) deg counter-clockwise from forward; spin seen from above
{rows}
# Servos (as urdf/pelican_arm.yaml): stall torque and no-load speed at 11.1 V (ROBOTIS e-Manual),
# SI units of the joint. Gains are own choices: ~30-45 rad/s closed-loop bandwidth on the
# unloaded arm (~20 rad/s with a 0.2 kg payload), near critical damping unloaded.
servos:
  - {{joint: arm_joint_1, kp: 1.0, kd: 0.05, effort_limit: {fmt(xl[0])}, velocity_limit: {fmt(xl[1])}}}  # XL430-W250, yaw
  - {{joint: arm_joint_2, kp: 10.0, kd: 0.6, effort_limit: {fmt(xm[0])}, velocity_limit: {fmt(xm[1])}}}  # XM430-W350
  - {{joint: arm_joint_3, kp: 5.0, kd: 0.2, effort_limit: {fmt(xm[0])}, velocity_limit: {fmt(xm[1])}}}  # XM430-W350
  - {{joint: arm_joint_4, kp: 1.5, kd: 0.04, effort_limit: {fmt(xl[0])}, velocity_limit: {fmt(xl[1])}}}  # XL430-W250
  # Fingers: one XL430-W250 and a 20 mm pinion give {fmt(mp.FINGER_STALL_N)} N per finger at stall; the
  # current limit is 10 N per finger: a 0.2 kg box held by friction needs 2 mu F >= m (g + a):
  # F >= 3.1 N at mu = 0.8 x 0.8 (the world's contact friction, multiplied by Bullet for the two
  # sides) and a = 10 m/s^2.
  - {{joint: finger_left_joint, kp: 300.0, kd: 2.0, effort_limit: 10.0, velocity_limit: {fmt(fv)}}}
  - {{joint: finger_right_joint, kp: 300.0, kd: 2.0, effort_limit: 10.0, velocity_limit: {fmt(fv)}}}
# The arm: yaw, then shoulder, elbow and wrist pitch. Tool point: between the finger domes'
# apexes (two on the left finger, one on the right, 25 mm below the palm), {fmt(-self.TOOL_POINT_M[2])} m below
# the wrist axis. Open, the apexes are 60 mm apart (a 40 mm box fits with 10 mm each side).
# home folds the arm under the body, above the feet.
arms:
  - name: arm
    joints: [arm_joint_1, arm_joint_2, arm_joint_3, arm_joint_4]
    tool_link: arm_link_4
    tool_point_m: {lst(self.TOOL_POINT_M)}
    home: {lst(self.HOME)}
    gripper:
      finger_joints: [finger_left_joint, finger_right_joint]
      finger_links: [finger_left, finger_right]
      palm_link: arm_link_4
      open_m: 0.029      # 1 mm inside the fingers' 0.03 m limit: no limit rows while open
      max_force_N: 10.0  # the finger servos' current limit
"""


# ---------------------------------------------------------------------------------------------
# 3. small_quad: Crazyflie-class, the conventions of gym-pybullet-drones' cf2x.urdf
# ---------------------------------------------------------------------------------------------
class SmallQuad:
    NAME = "small_quad"
    # Public numbers of gym-pybullet-drones' assets/cf2x.urdf (utiasDSL), which cites Förster,
    # "System identification of the Crazyflie 2.0 nano quadrocopter" (ETH, 2015) and Landry (MIT,
    # 2015): mass, base inertia and the <properties> element.
    MASS_KG = 0.027
    INERTIA_KGM2 = np.diag([1.4e-5, 1.4e-5, 2.17e-5])
    ARM_M = 0.0397
    KF_N_PER_RPM2 = 3.16e-10
    KM_NM_PER_RPM2 = 7.94e-12
    THRUST_TO_WEIGHT = 2.25
    PROP_RADIUS_M = 2.31348e-2
    PROPERTIES = ('arm="0.0397" kf="3.16e-10" km="7.94e-12" thrust2weight="2.25" '
                  'max_speed_kmh="30" gnd_eff_coeff="11.36859" prop_radius="2.31348e-2" '
                  'drag_coeff_xy="9.1785e-7" drag_coeff_z="10.311e-7" dw_coeff_1="2267.18" '
                  'dw_coeff_2=".16" dw_coeff_3="-.11"')
    # Props as in cf2x: prop0 front-left, prop1 back-left, prop2 back-right, prop3 front-right at
    # (±0.028, ±0.028) = 0.0397 m / sqrt(2). Spins: gym-pybullet-drones applies the yaw torque
    # -km (w0² - w1² + w2² - w3²) to the body (BaseAviary), so prop0 and prop2 turn ccw seen from
    # above, prop1 and prop3 cw.
    PROPS = [("prop0_link", 1, 1, "ccw"), ("prop1_link", -1, 1, "cw"),
             ("prop2_link", -1, -1, "ccw"), ("prop3_link", 1, -1, "cw")]
    # Own: a body cylinder out to the prop tips (0.0397 + 0.0231 m) and 29 mm tall (Bitcraze:
    # Crazyflie 2.1 is 92 x 92 x 29 mm), centred on the origin as cf2x's.
    BODY_RADIUS_M = 0.0628
    BODY_LENGTH_M = 0.029
    # Own estimate (cf2x has none: gym-pybullet-drones applies the commanded rpm at once): the
    # 7 x 16 mm coreless motors with 45 mm props of this class are usually given a first-order
    # lag of 15-30 ms; 20 ms up, and 30 ms down (unpowered spin-down).
    TIME_CONSTANT_UP_S = 0.02
    TIME_CONSTANT_DOWN_S = 0.03

    def __init__(self):
        a = round(self.ARM_M / math.sqrt(2.0), 3)  # 0.028 as cf2x writes it
        self.prop_positions = [(sx * a, sy * a, 0.0) for _, sx, sy, _ in self.PROPS]
        # max_rpm = sqrt(T/W m g / (4 kf)); gym-pybullet-drones uses g = 9.8, this g = 9.80665
        self.max_rpm = math.sqrt(self.THRUST_TO_WEIGHT * self.MASS_KG * G_MPS2 /
                                 (4.0 * self.KF_N_PER_RPM2))
        self.hover_rpm = math.sqrt(self.MASS_KG * G_MPS2 / (4.0 * self.KF_N_PER_RPM2))

    def urdf(self, header_lines):
        zero = 'ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"'
        i = self.INERTIA_KGM2
        body = (f'<cylinder radius="{fmt(self.BODY_RADIUS_M)}" '
                f'length="{fmt(self.BODY_LENGTH_M)}"/>')
        text = "<?xml version=\"1.0\"?>\n"
        text += "".join(f"<!-- {line} -->\n" for line in header_lines)
        text += f"""<robot name="{self.NAME}">

  <!-- gym-pybullet-drones reads these (BaseAviary._parseURDFParameters); urdfdom and aerowrench
       ignore the element and read the same constants from small_quad.yaml. cf2x's values. -->
  <properties {self.PROPERTIES}/>

  <link name="base_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="{fmt(self.MASS_KG)}"/>
      <inertia ixx="{fmt(i[0, 0])}" ixy="0.0" ixz="0.0" iyy="{fmt(i[1, 1])}" iyz="0.0" izz="{fmt(i[2, 2])}"/>
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        {body}
      </geometry>
      <material name="grey">
        <color rgba=".5 .5 .5 1"/>
      </material>
    </visual>
    <collision>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <geometry>
        {body}
      </geometry>
    </collision>
  </link>
"""
        for (name, _, _, spin), p in zip(self.PROPS, self.prop_positions):
            joint = name.replace("_link", "_joint")
            text += f"""
  <!-- {name}: massless; the prop (hub: inertial_origin) sits in the inertial origin, spins {spin} -->
  <link name="{name}">
    <inertial>
      <origin rpy="0 0 0" xyz="{vec(p)}"/>
      <mass value="0"/>
      <inertia {zero}/>
    </inertial>
  </link>
  <joint name="{joint}" type="fixed">
    <parent link="base_link"/>
    <child link="{name}"/>
  </joint>
"""
        text += f"""
  <link name="center_of_mass_link">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0"/>
      <mass value="0"/>
      <inertia {zero}/>
    </inertial>
  </link>
  <joint name="center_of_mass_joint" type="fixed">
    <parent link="base_link"/>
    <child link="center_of_mass_link"/>
  </joint>

</robot>
"""
        return text

    def yaml(self, title):
        ttw = self.THRUST_TO_WEIGHT
        rows = "\n".join(f"  - {{link: {n}, spin: {s}}}" for n, _, _, s in self.PROPS)
        return f"""# Actuators of urdf/{self.NAME}.urdf: {title}
# Generated by scripts/make_vehicles.py; read by sim::load_vehicle_config (src/sim/model/vehicle_config.hpp).
model: {self.NAME}.urdf
rotor_defaults:
  hub: inertial_origin              # cf2x convention: the prop sits in the massless link's <inertial>
  thrust_coeff_N_per_rpm2: {fmt(self.KF_N_PER_RPM2)}   # kf, cf2x.urdf <properties>
  drag_coeff_Nm_per_rpm2: {fmt(self.KM_NM_PER_RPM2)}    # km, cf2x.urdf <properties>
  min_speed_rpm: 0.0
  # thrust2weight {ttw} (cf2x): max_rpm = sqrt({ttw} m g / (4 kf)), m = {fmt(self.MASS_KG)} kg,
  # g = {G_MPS2} (gym-pybullet-drones takes g = 9.8: 21702.6 rpm). Hover: {self.hover_rpm:.1f} rpm.
  max_speed_rpm: {self.max_rpm:.6f}
  # Own estimate (cf2x has none; gym-pybullet-drones applies the commanded rpm at once): the 7 x 16
  # mm coreless motors with 45 mm props of Crazyflie-class vehicles are usually modelled with a
  # first-order lag of 15-30 ms; 20 ms spinning up, 30 ms down (unpowered spin-down).
  time_constant_up_s: {fmt(self.TIME_CONSTANT_UP_S)}
  time_constant_down_s: {fmt(self.TIME_CONSTANT_DOWN_S)}
rotors:  # cf2x order (prop0 front-left, prop1 back-left, prop2 back-right, prop3 front-right);
         # spins from the sign of gym-pybullet-drones' yaw torque, seen from above
{rows}
"""


# ---------------------------------------------------------------------------------------------
# Reading back: kinematics, mass properties and collision extents of a written URDF
# ---------------------------------------------------------------------------------------------
def floats(text, default="0 0 0"):
    return np.array([float(v) for v in (text if text is not None else default).split()])


class ParsedRobot:
    """The links, joints and collision shapes of a written URDF (only what this script writes)."""

    def __init__(self, xml_text):
        root = ET.fromstring(xml_text)
        self.links, self.joints = {}, []
        for link in root.findall("link"):
            inertial = link.find("inertial")
            data = {"mass": 0.0, "com": np.zeros(3), "I": np.zeros((3, 3)), "shapes": []}
            if inertial is not None:
                data["mass"] = float(inertial.find("mass").get("value"))
                origin = inertial.find("origin")
                data["com"] = floats(origin.get("xyz") if origin is not None else None)
                e = inertial.find("inertia")
                g = lambda k: float(e.get(k))
                data["I"] = np.array([[g("ixx"), g("ixy"), g("ixz")], [g("ixy"), g("iyy"),
                                      g("iyz")], [g("ixz"), g("iyz"), g("izz")]])
            for c in link.findall("collision"):
                origin = c.find("origin")
                xyz = floats(origin.get("xyz") if origin is not None else None)
                rpy = floats(origin.get("rpy") if origin is not None else None)
                geom = list(c.find("geometry"))[0]
                data["shapes"].append((geom.tag, dict(geom.attrib), xyz, rpy_matrix(rpy)))
            self.links[link.get("name")] = data
        for j in root.findall("joint"):
            origin = j.find("origin")
            axis = j.find("axis")
            self.joints.append({
                "name": j.get("name"), "type": j.get("type"),
                "parent": j.find("parent").get("link"), "child": j.find("child").get("link"),
                "xyz": floats(origin.get("xyz") if origin is not None else None),
                "axis": floats(axis.get("xyz")) if axis is not None else np.array([1.0, 0, 0])})
        children = {j["child"] for j in self.joints}
        self.root = next(name for name in self.links if name not in children)

    def poses(self, q=None):
        """Rotation and position of every link frame in the root frame; q: {joint name: value}."""
        q = q or {}
        poses = {self.root: (np.eye(3), np.zeros(3))}
        pending = list(self.joints)
        while pending:
            for j in list(pending):
                if j["parent"] not in poses:
                    continue
                r, p = poses[j["parent"]]
                p_child = p + r @ j["xyz"]
                value = q.get(j["name"], 0.0)
                if j["type"] in ("revolute", "continuous"):
                    r_child = r @ axis_rotation(j["axis"], value)
                else:
                    r_child = r
                    if j["type"] == "prismatic":
                        p_child = p_child + r @ (value * j["axis"])
                poses[j["child"]] = (r_child, p_child)
                pending.remove(j)
        return poses

    def mass_properties(self, q=None):
        poses = self.poses(q)
        parts = [mp.Part(n, d["mass"], poses[n][1] + poses[n][0] @ d["com"],
                         poses[n][0] @ d["I"] @ poses[n][0].T)
                 for n, d in self.links.items() if d["mass"] > 0]
        return mp.combine(parts)

    def shape_boxes(self, q=None):
        """Per link, the axis-aligned bounding box (lo, hi) of each collision shape, root frame."""
        out = {}
        for name, (r, p) in self.poses(q).items():
            boxes = []
            for tag, attrib, xyz, r_shape in self.links[name]["shapes"]:
                rot = r @ r_shape
                center = p + r @ xyz
                if tag == "box":
                    half = 0.5 * np.abs(rot) @ floats(attrib["size"])
                elif tag == "sphere":
                    half = np.full(3, float(attrib["radius"]))
                else:
                    radius, length = float(attrib["radius"]), float(attrib["length"])
                    a = rot[:, 2]
                    half = radius * np.sqrt(np.clip(1 - a * a, 0, 1)) + 0.5 * length * np.abs(a)
                boxes.append((center - half, center + half))
            out[name] = boxes
        return out

    def lowest_point(self, q=None, exclude=()):
        """(z, link) of the lowest collision point (of the links not in `exclude`)."""
        return min((lo[2], name) for name, boxes in self.shape_boxes(q).items()
                   if name not in exclude for lo, _ in boxes)

    def bodies(self):
        """Links grouped into rigid bodies (fixed joints merged) and each body's parent body."""
        body = {self.root: self.root}
        parent = {}
        pending = list(self.joints)
        while pending:
            for j in list(pending):
                if j["parent"] not in body:
                    continue
                if j["type"] == "fixed":
                    body[j["child"]] = body[j["parent"]]
                else:
                    body[j["child"]] = j["child"]
                    parent[j["child"]] = body[j["parent"]]
                pending.remove(j)
        return body, parent

    def closest_gap(self, q=None):
        """The smallest clearance between the bounding boxes of collision shapes of two bodies
        that the simulation tests against each other (neither the same rigid body nor parent
        and child), as (gap [m], link a, link b); (inf, ...) when there is no such pair."""
        body, parent = self.bodies()
        boxes = self.shape_boxes(q)
        best = (math.inf, "", "")
        names = [n for n in self.links if boxes[n]]
        for i, a in enumerate(names):
            for b in names[i + 1:]:
                ba, bb = body[a], body[b]
                if ba == bb or parent.get(ba) == bb or parent.get(bb) == ba:
                    continue
                for lo_a, hi_a in boxes[a]:
                    for lo_b, hi_b in boxes[b]:
                        gap = np.max(np.maximum(lo_b - hi_a, lo_a - hi_b))
                        best = min(best, (float(gap), a, b))
        return best


# ---------------------------------------------------------------------------------------------
# Checks
# ---------------------------------------------------------------------------------------------
FAILURES = []


def require(ok, message):
    if not ok:
        FAILURES.append(message)


def check_inertias(name, robot):
    for link, d in robot.links.items():
        if d["mass"] <= 0:
            continue
        e = np.linalg.eigvalsh(d["I"])
        require(e.min() > 0 and e.sum() - 2 * e.max() >= -1e-15,
                f"{name}: {link} inertia principal moments {e} (not positive or triangle)")


# Bullet keeps a 1 mm margin around every convex shape (world_settings.hpp): bodies it tests
# against each other start at least this far apart (the closed fingers are 2 mm apart by design).
MIN_GAP_M = 0.0015


def check_vehicle(name, robot, bare_links, mass, com, home_q, stated_lowest, min_gap_m=MIN_GAP_M):
    m, c, inertia = robot.mass_properties()
    require(abs(m - mass) < 1e-12, f"{name}: total mass {m} kg, designed {mass} kg")
    require(np.linalg.norm(c - com) < 1e-12, f"{name}: centre of mass {c}, designed {com}")
    e = np.linalg.eigvalsh(inertia)
    require(e.min() > 0 and e.sum() - 2 * e.max() >= 0, f"{name}: whole-body inertia {e}")
    # the bare vehicle (base and rotors) has its centre of mass at the origin
    parts = [mp.Part(n, robot.links[n]["mass"], robot.poses()[n][1] + robot.links[n]["com"],
                     robot.links[n]["I"]) for n in bare_links if robot.links[n]["mass"] > 0]
    _, c_bare, _ = mp.combine(parts)
    require(np.linalg.norm(c_bare) < 1e-12, f"{name}: bare vehicle's centre of mass {c_bare}")
    check_inertias(name, robot)
    z, link = robot.lowest_point()
    require(abs(z - stated_lowest[0]) < 1e-12,
            f"{name}: lowest collision point z = {z} ({link}), stated {stated_lowest[0]}")
    require(z > -1.0, f"{name}: z = {z} would be below the ground with the base at 1 m")
    for label, q in (("zero joint positions", {}), ("home", home_q)):
        if q is None:
            continue
        gap, a, b = robot.closest_gap(q)
        require(gap >= min_gap_m,
                f"{name}: at {label} the collision boxes of {a} and {b} are {gap} m apart")
    if home_q is not None:
        z_home, link_home = robot.lowest_point(home_q, exclude=bare_links)
        require(abs(z_home - stated_lowest[1]) < 1e-12,
                f"{name}: at home the arm's lowest point is z = {z_home} ({link_home}), "
                f"stated {stated_lowest[1]}")
        feet = min((lo[2], n) for n in bare_links for lo, _ in robot.shape_boxes()[n])
        require(z_home > feet[0], f"{name}: at home the arm reaches z = {z_home}, below the "
                f"feet at {feet[0]}: it could not land")


# ---------------------------------------------------------------------------------------------
# Assembly
# ---------------------------------------------------------------------------------------------
def lowest_text(robot, home_q, feet, bare_links):
    z0, link0 = robot.lowest_point()
    text = f"Lowest collision point at zero joint positions: z = {fmt(round(z0, 9))} m ({link0})"
    if home_q is None:
        return text + ".", (z0, None)
    zh, linkh = robot.lowest_point(home_q, exclude=bare_links)
    return (text + f"; the feet at z = {fmt(feet)} m; at the arm's home pose the arm's lowest "
            f"point is z = {fmt(round(zh, 9))} m ({linkh}).", (z0, zh))


def arm_vehicle(design, title, extra_header):
    links, joints = design.links_and_joints()
    bare = ["base_link"] + [r[0] for r in design.ROTORS]
    bare_mass = sum(l.inertial()[0] for l in links if l.name in bare)
    arm_mass = sum(l.inertial()[0] for l in links if l.name not in bare)
    require(abs(arm_mass - design.arm_mass()) < 1e-12,
            f"{design.NAME}: arm mass {arm_mass}, designed {design.arm_mass()}")
    mass = bare_mass + arm_mass
    arm_joints = [j.name for j in joints if j.name.startswith("arm_joint")]
    home_q = dict(zip(arm_joints, design.HOME))
    feet = design.FOOT["z"] - design.FOOT["radius"]
    header = ["Generated by scripts/make_vehicles.py (numbers and sources in that file, helpers "
              "from scripts/model_parts.py); edit those, not this file.", title,
              "Frames: x forward, y left, z up (REP 103); metres, kilograms, seconds."]
    header += extra_header
    # two passes: the lowest point goes into the header, which does not move anything
    draft = ParsedRobot(robot_xml(design.NAME, header, links, joints))
    lowest_line, stated = lowest_text(draft, home_q, feet, bare)
    text = robot_xml(design.NAME, header + [lowest_line], links, joints)
    robot = ParsedRobot(text)
    # the design's centre of mass from the solids as built (zero joint positions: every link
    # frame is a translation of the base's), against the one read back from the file
    poses = robot.poses()
    massive = [l for l in links if l.inertial() is not None]
    com = sum(l.inertial()[0] * (poses[l.name][1] + l.inertial()[1]) for l in massive) / mass
    check_vehicle(design.NAME, robot, bare, mass, com, home_q, stated)
    return text, mass, robot


def build():
    files = {}
    summary = []

    xq = XQuad()
    title = (f"X quadrotor (PX4 rotor order), arm {fmt(xq.ARM_LENGTH_M)} m at 45 deg, with a "
             f"two-joint pitch arm ({fmt(xq.UPPER_ARM_M)} + "
             f"{fmt(xq.FOREARM_TO_FLANGE_M - xq.PROBE_BALL['center'][2])} m) "
             "and a rigid probe.")
    extra = ["Rotors (PX4 Quadrotor X): 1 front-right ccw, 2 back-left ccw, 3 front-left cw, "
             "4 back-right cw, seen from above, hubs 0.035 m above the arm plane. Rotor constants, "
             "motor lags and servo gains are in the vehicle YAML beside this file."]
    text, mass, robot = arm_vehicle(xq, title, extra)
    files[f"{xq.NAME}.urdf"] = text
    files[f"{xq.NAME}.yaml"] = xq.yaml(title, mass)
    summary.append((xq.NAME, mass, robot))

    hx = Hexa()
    title = (f"X6 hexacopter, arm {fmt(hx.ARM_LENGTH_M)} m, with a yaw + three-pitch arm and a "
             "two-finger gripper.")
    extra = ["Rotors: rotor_k at 30 + 60 (k - 1) deg counter-clockwise from forward, 0.035 m "
             "above the arm plane; odd k spin ccw, even k cw, seen from above. Rotor constants, "
             "motor lags and servo gains are in the vehicle YAML beside this file."]
    text, mass, robot = arm_vehicle(hx, title, extra)
    files[f"{hx.NAME}.urdf"] = text
    files[f"{hx.NAME}.yaml"] = hx.yaml(title, mass)
    summary.append((hx.NAME, mass, robot))

    sq = SmallQuad()
    title = ("Crazyflie-class quadrotor written the way gym-pybullet-drones' cf2x.urdf is: "
             "massless prop links on fixed joints without an origin, each prop's position in "
             "its link's inertial origin.")
    header = ["Generated by scripts/make_vehicles.py (numbers and sources in that file); edit "
              "that, not this file.", title,
              "Mass, inertia, arm and <properties>: cf2x.urdf (gym-pybullet-drones). Frames: x "
              "forward, y left, z up (REP 103); metres, kilograms, seconds."]
    draft = ParsedRobot(sq.urdf(header))
    z0, _ = draft.lowest_point()
    header.append(f"Lowest collision point: z = {fmt(round(z0, 9))} m (the body cylinder).")
    text = sq.urdf(header)
    robot = ParsedRobot(text)
    check_vehicle(sq.NAME, robot, list(robot.links), sq.MASS_KG, np.zeros(3), None, (z0, None))
    m, _, inertia = robot.mass_properties()
    require(np.abs(inertia - sq.INERTIA_KGM2).max() < 1e-18, f"small_quad: inertia {inertia}")
    files[f"{sq.NAME}.urdf"] = text
    files[f"{sq.NAME}.yaml"] = sq.yaml(title)
    summary.append((sq.NAME, m, robot))
    return files, summary


def main():
    args = sys.argv[1:]
    check_only = "--check" in args
    args = [a for a in args if a != "--check"]
    root = pathlib.Path(__file__).resolve().parent.parent
    out = pathlib.Path(args[0]) if args else root / "urdf"
    files, summary = build()
    if FAILURES:
        sys.exit("make_vehicles: " + "\n  ".join(FAILURES))
    if check_only:
        stale = [n for n, t in files.items()
                 if not (out / n).is_file() or (out / n).read_text() != t]
        if stale:
            sys.exit(f"make_vehicles: {', '.join(stale)} in {out} differ from what the script "
                     "writes; run scripts/make_vehicles.py")
        print(f"make_vehicles: {len(files)} files in {out} up to date")
        return
    out.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        (out / name).write_text(text)
    for name, mass, robot in summary:
        m, c, inertia = robot.mass_properties()
        z, link = robot.lowest_point()
        print(f"{name}: {fmt(round(m, 6))} kg, COM {vec(np.round(c, 6))}, principal inertia "
              f"{vec(np.round(np.linalg.eigvalsh(inertia), 8))}, lowest z = {z:.4f} ({link})")


if __name__ == "__main__":
    main()
