#!/usr/bin/python3
"""Writes the four aerowrench vehicle models to urdf/ from the numbers in scripts/model_parts.py.

  pelican.urdf               the paper's AscTec Pelican (Section 7.1)
  pelican_pendulum.urdf      + the hook pendulum of case study B (Section 7.2.2)
  pelican_arm.urdf           + a 3-joint Dynamixel arm with a two-finger gripper
  pelican_arm_pendulum.urdf  + both

Every inertial is computed here from the solids that make up its link (boxes, cylinders, spheres
of stated mass), and the base link of the vehicle is chosen so that base + rotors have exactly
the paper's mass and inertia about the vehicle's centre of mass (the base_link origin). The
script checks that and exits non-zero otherwise.

Usage: /usr/bin/python3 scripts/make_urdf.py [output_dir]   (default: <repo>/urdf)
"""

import math
import pathlib
import sys

import numpy as np

import model_parts as mp

MESH_DIR = "../meshes"  # mesh paths are relative to the URDF file


def fmt(x):
    return f"{x + 0.0:.15g}"


def vec(v):
    return " ".join(fmt(float(c)) for c in v)


def inertial_xml(mass, com, inertia, indent="    "):
    i = inertia
    return (f"{indent}<inertial>\n"
            f"{indent}  <origin xyz=\"{vec(com)}\" rpy=\"0 0 0\"/>\n"
            f"{indent}  <mass value=\"{fmt(mass)}\"/>\n"
            f"{indent}  <inertia ixx=\"{fmt(i[0, 0])}\" ixy=\"{fmt(i[0, 1])}\" "
            f"ixz=\"{fmt(i[0, 2])}\" iyy=\"{fmt(i[1, 1])}\" iyz=\"{fmt(i[1, 2])}\" "
            f"izz=\"{fmt(i[2, 2])}\"/>\n"
            f"{indent}</inertial>\n")


def mesh_visual(name, material, xyz=(0, 0, 0), indent="    "):
    return (f"{indent}<visual>\n"
            f"{indent}  <origin xyz=\"{vec(xyz)}\" rpy=\"0 0 0\"/>\n"
            f"{indent}  <geometry><mesh filename=\"{MESH_DIR}/{name}.stl\"/></geometry>\n"
            f"{indent}  <material name=\"{material}\"/>\n"
            f"{indent}</visual>\n")


def collision(geometry, xyz=(0, 0, 0), rpy=(0, 0, 0), indent="    "):
    return (f"{indent}<collision>\n"
            f"{indent}  <origin xyz=\"{vec(xyz)}\" rpy=\"{vec(rpy)}\"/>\n"
            f"{indent}  <geometry>{geometry}</geometry>\n"
            f"{indent}</collision>\n")


def box_geom(size):
    return f"<box size=\"{vec(size)}\"/>"


def sphere_geom(r):
    return f"<sphere radius=\"{fmt(r)}\"/>"


def cylinder_geom(r, length):
    return f"<cylinder radius=\"{fmt(r)}\" length=\"{fmt(length)}\"/>"


def link_xml(name, comment, inertial, visuals, collisions):
    body = "".join(visuals) + "".join(collisions)
    return f"  <!-- {comment} -->\n  <link name=\"{name}\">\n{inertial}{body}  </link>\n"


def joint_xml(name, kind, parent, child, xyz, axis=None, limit=None, dynamics=None,
              comment=None):
    text = f"  <!-- {comment} -->\n" if comment else ""
    text += f"  <joint name=\"{name}\" type=\"{kind}\">\n"
    text += f"    <parent link=\"{parent}\"/>\n    <child link=\"{child}\"/>\n"
    text += f"    <origin xyz=\"{vec(xyz)}\" rpy=\"0 0 0\"/>\n"
    if axis is not None:
        text += f"    <axis xyz=\"{vec(axis)}\"/>\n"
    if limit is not None:
        lo, hi, effort, velocity = limit
        text += (f"    <limit lower=\"{fmt(lo)}\" upper=\"{fmt(hi)}\" effort=\"{fmt(effort)}\" "
                 f"velocity=\"{fmt(velocity)}\"/>\n")
    if dynamics is not None:
        text += f"    <dynamics damping=\"{fmt(dynamics[0])}\" friction=\"{fmt(dynamics[1])}\"/>\n"
    return text + "  </joint>\n"


MATERIALS = """  <material name="carbon"><color rgba="0.15 0.15 0.17 1"/></material>
  <material name="rotor"><color rgba="0.55 0.75 0.95 0.6"/></material>
  <material name="servo"><color rgba="0.08 0.08 0.08 1"/></material>
  <material name="aluminium"><color rgba="0.75 0.76 0.78 1"/></material>
  <material name="rubber"><color rgba="0.85 0.45 0.1 1"/></material>
  <material name="brass"><color rgba="0.8 0.65 0.25 1"/></material>
"""


# ---------------------------------------------------------------------------------------------
# Vehicle
# ---------------------------------------------------------------------------------------------
def rotor_part(position):
    size = (2 * mp.ROTOR_RADIUS_M, mp.ROTOR_BLADE_WIDTH_M, mp.ROTOR_BLADE_THICKNESS_M)
    return mp.Part("propeller", mp.ROTOR_MASS_KG, position, mp.box_inertia(mp.ROTOR_MASS_KG, size))


def base_inertial():
    """Base link mass, COM and inertia about its COM such that base + 4 rotors = the paper's."""
    rotors = [rotor_part(p) for _, p, _ in mp.ROTORS]
    m_rotors = sum(r.mass for r in rotors)
    m_base = mp.VEHICLE_MASS_KG - m_rotors
    # total COM at the origin: m_base c + Σ m_r p_r = 0
    c = -sum(r.mass * r.center for r in rotors) / m_base
    about_origin = mp.VEHICLE_INERTIA_KGM2 - mp.inertia_about_origin(rotors)
    return m_base, c, mp.shift_inertia_to_com(m_base, c, about_origin), rotors


def check_vehicle():
    m_base, c, i_base, rotors = base_inertial()
    mass, com, inertia = mp.combine([mp.Part("base", m_base, c, i_base)] + rotors)
    ok = (abs(mass - mp.VEHICLE_MASS_KG) < 1e-15 and np.linalg.norm(com) < 1e-15
          and np.abs(inertia - mp.VEHICLE_INERTIA_KGM2).max() < 1e-15)
    principal = np.linalg.eigvalsh(i_base)
    ok = ok and principal.min() > 0 and principal.sum() - 2 * principal.max() >= 0
    if not ok:
        sys.exit(f"make_urdf: vehicle total {mass} kg, COM {com}, inertia\n{inertia}")


def vehicle_links(extra_base_visuals=""):
    m_base, c, i_base, rotors = base_inertial()
    hub_size, hub_center = mp.HUB_SIZE_M, mp.HUB_CENTER_M
    beam = 2 * mp.ARM_BEAM_REACH_M
    s = mp.ARM_BEAM_SECTION_M
    collisions = [
        collision(box_geom(hub_size), hub_center),
        collision(box_geom((beam, s, s))),
        collision(box_geom((s, beam, s))),
    ]
    for sx in (-1, 1):
        for sy in (-1, 1):
            collisions.append(collision(sphere_geom(mp.FOOT_RADIUS_M),
                                        (sx * mp.LEG_FOOT_M, sy * mp.LEG_FOOT_M, mp.FOOT_Z_M)))
    text = link_xml(
        "base_link",
        "AscTec Pelican frame. Origin = centre of mass of the bare vehicle (base + 4 rotors), "
        f"total {mp.VEHICLE_MASS_KG} kg and I = diag(3.4, 3.4, 4.7)e-3 kg m^2 about it (paper, "
        f"Section 7.1). This link carries {fmt(m_base)} kg; its inertial is the paper's minus "
        "the rotors' (computed by scripts/make_urdf.py). Collision: hub box, arm beams, foot "
        "spheres (lowest point z = -0.19 m).",
        inertial_xml(m_base, c, i_base),
        [mesh_visual("pelican_frame", "carbon")] + ([extra_base_visuals]
                                                   if extra_base_visuals else []),
        collisions)
    for (name, position, spin), part in zip(mp.ROTORS, rotors):
        text += link_xml(
            name,
            f"{name}: propeller (RotorS mass_rotor 0.01 kg, radius 0.128 m), spins {spin} seen "
            "from above. Link z axis = thrust direction; origin = rotor hub, the thrust "
            "application point.",
            inertial_xml(part.mass, (0, 0, 0), part.inertia),
            [mesh_visual("pelican_rotor", "rotor")],
            [collision(cylinder_geom(mp.ROTOR_RADIUS_M, 0.004))])
        text += joint_xml(f"{name}_joint", "fixed", "base_link", name, position)
    return text


# ---------------------------------------------------------------------------------------------
# Arm
# ---------------------------------------------------------------------------------------------
def servo_part(label, mass, center, horn_axis):
    size = mp.x430_box(horn_axis)
    return mp.Part(label, mass, center, mp.box_inertia(mass, size))


def box_part(label, spec, center=None):
    c = spec.get("center", center) if center is None else center
    return mp.Part(label, spec["mass"], c, mp.box_inertia(spec["mass"], spec["size"]))


def arm_links():
    tube = mp.UPPER_ARM_TUBE
    tube_center = (0.0, 0.0, -0.5 * tube["size"][2])
    yaw_servo_center = (0.0, 0.0, 0.5 * (mp.JOINT1_Z_M - 0.004) + 0.001)
    links = {
        "arm_mount": [box_part("mount plate", mp.ARM_MOUNT_PLATE),
                      servo_part("XL430-W250 (joint 1)", mp.XL430_MASS_KG, yaw_servo_center,
                                 "z")],
        "arm_link_1": [box_part("bracket", mp.LINK1_BRACKET),
                       servo_part("XM430-W350 (joint 2)", mp.XM430_MASS_KG,
                                  (0.0, 0.0, mp.JOINT2_Z_M), "y")],
        "arm_link_2": [box_part("upper-arm bracket and tube", tube, tube_center),
                       servo_part("XL430-W250 (joint 3)", mp.XL430_MASS_KG,
                                  (0.0, 0.0, -mp.UPPER_ARM_LENGTH_M), "y")],
        "arm_link_3": [box_part("forearm bracket", mp.FOREARM_TUBE),
                       servo_part("XL430-W250 (gripper)", mp.XL430_MASS_KG,
                                  mp.GRIPPER_SERVO_CENTER_M, "x"),
                       box_part("palm with rack guides", mp.PALM)],
    }
    fx, fy, fz = mp.FINGER["size"]
    for side, name in ((1.0, "finger_left"), (-1.0, "finger_right")):
        links[name] = [box_part("finger", mp.FINGER, (0.0, side * 0.5 * fy, -0.5 * fz))]
    return links


def arm_mass():
    return sum(p.mass for parts in arm_links().values() for p in parts)


ARM_COMMENTS = {
    "arm_mount": "mount plate (12 g, estimate) and the XL430-W250 of joint 1 (57.2 g, ROBOTIS "
                 "e-Manual), fixed under the hub",
    "arm_link_1": "yaw bracket (10 g, estimate) carrying the XM430-W350 of joint 2 (82 g, ROBOTIS "
                  "e-Manual)",
    "arm_link_2": "upper arm: bracket and tube (15 g, estimate) and the XL430-W250 of joint 3 "
                  "(57.2 g) at the elbow",
    "arm_link_3": "forearm: bracket (10 g, estimate), the gripper's XL430-W250 (57.2 g) and the "
                  "palm with the rack guides (12 g, estimate)",
    "finger_left": "left finger with its rack and a 20 mm wide rubber pad (8 g, estimate) with two 6 mm "
                   "domes, at x = -7 and +7 mm, 25 mm below the palm, 2 mm proud of the pad; "
                   "their apexes 1 mm from the middle when closed",
    "finger_right": "right finger with its rack and a 20 mm wide rubber pad (8 g, estimate) with one 6 mm "
                    "dome, at x = 0, 25 mm below the palm, 2 mm proud of the pad; its apex 1 mm "
                    "from the middle when closed",
}


def arm_collisions(name):
    if name == "arm_mount":
        return [collision(box_geom(mp.x430_box("z")),
                          (0.0, 0.0, 0.5 * (mp.JOINT1_Z_M - 0.004) + 0.001))]
    if name == "arm_link_1":
        return [collision(box_geom(mp.x430_box("y")), (0.0, 0.0, mp.JOINT2_Z_M))]
    if name == "arm_link_2":
        length = mp.UPPER_ARM_TUBE["size"][2]
        return [collision(box_geom((0.012, 0.016, length - 0.03)),
                          (0.0, 0.0, -0.030 - 0.5 * (length - 0.03))),
                collision(box_geom(mp.x430_box("y")), (0.0, 0.0, -mp.UPPER_ARM_LENGTH_M))]
    if name == "arm_link_3":
        return [collision(box_geom(mp.x430_box("x")), mp.GRIPPER_SERVO_CENTER_M),
                collision(box_geom(mp.PALM["size"]), mp.PALM["center"])]
    side = 1.0 if name == "finger_left" else -1.0
    fx, fy, fz = mp.FINGER["size"]
    d, apex = mp.FINGER_DOME, mp.FINGER_DOME_APEX_M
    face = apex + mp.FINGER_PAD_RECESS_M  # the pad's inner face, from the middle
    pad = collision(box_geom((fx, fy - face, fz)), (0.0, side * 0.5 * (fy + face), -0.5 * fz))
    dome_x = (-d["x"], d["x"]) if name == "finger_left" else (0.0,)
    domes = [collision(sphere_geom(d["radius"]), (x, side * (apex + d["radius"]), d["z"]))
             for x in dome_x]
    return [pad] + domes


def arm_xml():
    links = arm_links()
    text = ""
    materials = {"arm_mount": "servo", "arm_link_1": "servo", "arm_link_2": "aluminium",
                 "arm_link_3": "aluminium", "finger_left": "rubber", "finger_right": "rubber"}
    for name, parts in links.items():
        mass, com, inertia = mp.combine(parts)
        text += link_xml(name, ARM_COMMENTS[name] + f"; {fmt(mass)} kg in total",
                         inertial_xml(mass, com, inertia), [mesh_visual(name, materials[name])],
                         arm_collisions(name))
    text += joint_xml("arm_mount_joint", "fixed", "base_link", "arm_mount",
                      (0.0, 0.0, mp.ARM_MOUNT_Z_M))
    xl = (mp.XL430_STALL_NM, mp.XL430_NO_LOAD_RADPS)
    xm = (mp.XM430_STALL_NM, mp.XM430_NO_LOAD_RADPS)
    text += joint_xml(
        "arm_joint_1", "revolute", "arm_mount", "arm_link_1", (0.0, 0.0, mp.JOINT1_Z_M),
        (0, 0, 1), (*mp.JOINT_LIMITS["arm_joint_1"], *xl),
        comment="shoulder yaw, XL430-W250 at 11.1 V: stall 1.4 N m, no-load 57 rpm = 5.97 rad/s")
    text += joint_xml(
        "arm_joint_2", "revolute", "arm_link_1", "arm_link_2", (0.0, 0.0, mp.JOINT2_Z_M),
        (0, 1, 0), (*mp.JOINT_LIMITS["arm_joint_2"], *xm),
        comment="shoulder pitch (+ swings the arm backwards), XM430-W350 at 11.1 V: stall 3.8 N m, "
                "no-load 43 rpm = 4.50 rad/s")
    text += joint_xml(
        "arm_joint_3", "revolute", "arm_link_2", "arm_link_3",
        (0.0, 0.0, -mp.UPPER_ARM_LENGTH_M), (0, 1, 0), (*mp.JOINT_LIMITS["arm_joint_3"], *xl),
        comment="elbow pitch, XL430-W250 at 11.1 V")
    finger_limit = (0.0, mp.FINGER_STROKE_M, mp.FINGER_STALL_N, mp.FINGER_NO_LOAD_MPS)
    for name, axis in (("finger_left", (0, 1, 0)), ("finger_right", (0, -1, 0))):
        text += joint_xml(
            f"{name}_joint", "prismatic", "arm_link_3", name,
            (0.0, 0.0, mp.FINGER_JOINT_Z_M), axis, finger_limit,
            comment=f"{name}: 0 = closed .. {fmt(mp.FINGER_STROKE_M)} m open. One XL430-W250 "
                    "drives both racks through a 20 mm pinion: per finger F = 1.4 N m / (2 x "
                    f"0.02 m) = {fmt(mp.FINGER_STALL_N)} N, v = 5.97 rad/s x 0.02 m = "
                    f"{fmt(mp.FINGER_NO_LOAD_MPS)} m/s. Each finger is driven as its own servo "
                    "joint (no mimic).")
    return text


# ---------------------------------------------------------------------------------------------
# Pendulum
# ---------------------------------------------------------------------------------------------
def pendulum_parts():
    rod_length = mp.PENDULUM_LENGTH_M - mp.PENDULUM_BOB_RADIUS_M
    rod = mp.Part("rod", mp.PENDULUM_ROD_MASS_KG, (0.0, 0.0, -0.5 * rod_length),
                  mp.cylinder_z_inertia(mp.PENDULUM_ROD_MASS_KG, mp.PENDULUM_ROD_RADIUS_M,
                                        rod_length))
    bob = mp.Part("bob", mp.PENDULUM_BOB_MASS_KG, (0.0, 0.0, -mp.PENDULUM_LENGTH_M),
                  mp.sphere_inertia(mp.PENDULUM_BOB_MASS_KG, mp.PENDULUM_BOB_RADIUS_M))
    return [rod, bob]


def hook_visual():
    return mesh_visual("pendulum_hook", "aluminium", mp.HOOK_POSITION_M)


def pendulum_xml():
    gimbal_inertia = mp.sphere_inertia(mp.PENDULUM_GIMBAL_MASS_KG, 0.005)
    mass, com, inertia = mp.combine(pendulum_parts())
    limit = (-mp.PENDULUM_SWING_LIMIT_RAD, mp.PENDULUM_SWING_LIMIT_RAD, 0.0, 50.0)
    dyn = (mp.PENDULUM_DAMPING_NMS, 0.0)
    text = link_xml("pendulum_gimbal",
                    "tiny link between the two passive revolutes of the hook (1 g)",
                    inertial_xml(mp.PENDULUM_GIMBAL_MASS_KG, (0, 0, 0), gimbal_inertia), [], [])
    text += link_xml(
        "pendulum_link",
        f"rod ({fmt(mp.PENDULUM_ROD_MASS_KG)} kg) and bob ({fmt(mp.PENDULUM_BOB_MASS_KG)} kg, "
        f"r = {fmt(mp.PENDULUM_BOB_RADIUS_M)} m) with its centre {fmt(mp.PENDULUM_LENGTH_M)} m "
        "below the hook; with the gimbal 0.15 kg in total (paper, Section 7.2.2: about 0.15 kg, "
        "0.21 m)",
        inertial_xml(mass, com, inertia), [mesh_visual("pendulum", "brass")],
        [collision(sphere_geom(mp.PENDULUM_BOB_RADIUS_M), (0.0, 0.0, -mp.PENDULUM_LENGTH_M))])
    text += joint_xml(
        "pendulum_joint_x", "revolute", "base_link", "pendulum_gimbal", mp.HOOK_POSITION_M,
        (1, 0, 0), limit, dyn,
        comment="hook, 0.15 m behind the vertical axis under rotor 1's arm (paper: about 15 cm "
                "off the axis). Passive (effort 0); damping 0.002 N m s/rad is a damping ratio "
                "of about 0.02 (estimate); the simulator must apply it itself (Bullet ignores "
                "joint damping)")
    text += joint_xml("pendulum_joint_y", "revolute", "pendulum_gimbal", "pendulum_link",
                      (0, 0, 0), (0, 1, 0), limit, dyn, comment="second passive axis of the hook")
    return text


# ---------------------------------------------------------------------------------------------
HEADER = """<?xml version="1.0"?>
<!-- Generated by scripts/make_urdf.py from scripts/model_parts.py; edit those, not this file. -->
<!-- {title} -->
<!-- Frames: x forward, y left, z up (REP 103); metres, kilograms, seconds. -->
<!-- Rotors (eq. (3) of the paper): 1 back, 2 left, 3 front, 4 right at l = 0.21 m; 1 and 3 spin
     counter-clockwise seen from above, 2 and 4 clockwise. Rotor constants, motor lags and servo
     gains are in the vehicle YAML beside this file. -->
<robot name="{name}">
"""


def model(name, title, with_arm, with_pendulum):
    text = HEADER.format(name=name, title=title) + MATERIALS
    text += vehicle_links(hook_visual() if with_pendulum else "")
    if with_arm:
        text += arm_xml()
    if with_pendulum:
        text += pendulum_xml()
    return text + "</robot>\n"


MODELS = [
    ("pelican", "AscTec Pelican, the paper's vehicle (Section 7.1).", False, False),
    ("pelican_pendulum", "AscTec Pelican with the hook pendulum of case study B (Section 7.2.2).",
     False, True),
    ("pelican_arm", "AscTec Pelican with a 3-joint Dynamixel arm and a two-finger gripper "
     f"({arm_mass():.4f} kg).", True, False),
    ("pelican_arm_pendulum", "AscTec Pelican with the arm and gripper and the case-B pendulum.",
     True, True),
]


ROTOR_YAML = """rotor_defaults:
  thrust_coeff_Ns2: 1.8e-5     # rho_u in (3), paper Section 7.1 (the controller's nominal value)
  drag_coeff_Nms2: 8.0e-7      # c in (3), paper Section 7.1
  min_speed_radps: 0.0         # no idle speed: neither the paper nor RotorS gives one
  max_speed_radps: 838.0       # RotorS pelican.xacro max_rot_velocity (thrust/weight about 4.3)
  time_constant_up_s: 0.0125   # RotorS pelican.xacro time_constant_up (not identified, it says)
  time_constant_down_s: 0.025  # RotorS pelican.xacro time_constant_down
rotors:  # mixer order; eq. (3): 1 back, 2 left, 3 front, 4 right; spin seen from above
  - {link: rotor_1, spin: ccw}
  - {link: rotor_2, spin: cw}
  - {link: rotor_3, spin: ccw}
  - {link: rotor_4, spin: cw}
"""


def servo_yaml():
    xl_v, xm_v, f_v = mp.XL430_NO_LOAD_RADPS, mp.XM430_NO_LOAD_RADPS, mp.FINGER_NO_LOAD_MPS
    return f"""# Servos: tau = clamp(kp (q* - q) - kd qdot) within the DC-motor envelope of effort_limit (stall
# torque at 11.1 V, ROBOTIS e-Manual) and velocity_limit (no-load speed at 11.1 V); SI units of
# the joint (N m/rad, N m s/rad, N m, rad/s; fingers N/m, N s/m, N, m/s). Gains are own choices:
# about 30-50 rad/s closed-loop bandwidth on the hanging arm, near critical damping.
servos:
  - {{joint: arm_joint_1, kp: 1.0, kd: 0.05, effort_limit: {fmt(mp.XL430_STALL_NM)}, velocity_limit: {fmt(xl_v)}}}  # XL430-W250, yaw
  - {{joint: arm_joint_2, kp: 3.0, kd: 0.15, effort_limit: {fmt(mp.XM430_STALL_NM)}, velocity_limit: {fmt(xm_v)}}}  # XM430-W350
  - {{joint: arm_joint_3, kp: 1.0, kd: 0.04, effort_limit: {fmt(mp.XL430_STALL_NM)}, velocity_limit: {fmt(xl_v)}}}  # XL430-W250
  # Fingers: one XL430-W250 and a 20 mm pinion give {fmt(mp.FINGER_STALL_N)} N per finger at stall;
  # the gripper servo's current limit is set to 10 N per finger so grasps do not crush objects
  # (nor make Bullet contacts penetrate).
  - {{joint: finger_left_joint, kp: 300.0, kd: 2.0, effort_limit: 10.0, velocity_limit: {fmt(f_v)}}}
  - {{joint: finger_right_joint, kp: 300.0, kd: 2.0, effort_limit: 10.0, velocity_limit: {fmt(f_v)}}}
# The arm that reach, grasp and place tasks use (src/sim/model/vehicle_config.hpp "arms"). Tool
# point: between the finger domes; the finger joints sit {fmt(-mp.FINGER_JOINT_Z_M)} m below joint 3 and the domes
# {fmt(-mp.FINGER_DOME["z"])} m below the finger frames.
arms:
  - name: arm
    joints: [arm_joint_1, arm_joint_2, arm_joint_3]
    tool_link: arm_link_3
    tool_point_m: [0.0, 0.0, {fmt(mp.FINGER_JOINT_Z_M + mp.FINGER_DOME["z"])}]
    gripper:
      finger_joints: [finger_left_joint, finger_right_joint]
      finger_links: [finger_left, finger_right]
      palm_link: arm_link_3
      open_m: 0.029      # 1 mm inside the fingers' 0.03 m limit: no limit rows while open
      max_force_N: 10.0  # the finger servos' current limit
"""


def vehicle_yaml(name, title, with_arm):
    text = (f"# Actuators of urdf/{name}.urdf: {title}\n"
            "# Generated by scripts/make_urdf.py; read by sim::load_vehicle_config "
            "(src/sim/model/vehicle_config.hpp).\n"
            f"model: {name}.urdf\n" + ROTOR_YAML)
    return text + (servo_yaml() if with_arm else "")


def main():
    check_vehicle()
    root = pathlib.Path(__file__).resolve().parent.parent
    out = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else root / "urdf"
    out.mkdir(parents=True, exist_ok=True)
    for name, title, arm, pendulum in MODELS:
        (out / f"{name}.urdf").write_text(model(name, title, arm, pendulum))
        (out / f"{name}.yaml").write_text(vehicle_yaml(name, title, arm))
        print(f"{name}.urdf, {name}.yaml")
    m_base, c, i_base, _ = base_inertial()
    print(f"base_link: {fmt(m_base)} kg, COM {vec(c)}, principal "
          f"{vec(np.linalg.eigvalsh(i_base))}; arm {arm_mass():.4f} kg")


if __name__ == "__main__":
    main()
