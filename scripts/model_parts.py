"""Shared geometry, masses and solid-body helpers for the aerowrench vehicle models.

Used by scripts/make_meshes.py (visual meshes in meshes/) and scripts/make_urdf.py (urdf/*.urdf),
so that the meshes, the collision primitives and the inertials all come from the same numbers.
Run with /usr/bin/python3 (Debian's numpy).

Frames: URDF conventions (REP 103), x forward, y left, z up, metres, kilograms.
The Pelican's base_link origin is the centre of mass of the bare vehicle (pelican.urdf).
"""

import math

import numpy as np

# ---------------------------------------------------------------------------------------------
# The vehicle: AscTec Pelican as flown in the paper (Section 7.1) and as modelled by ETH RotorS
# (rotors_description/urdf/pelican.xacro).
# ---------------------------------------------------------------------------------------------
VEHICLE_MASS_KG = 1.2  # paper, Section 7.1
VEHICLE_INERTIA_KGM2 = np.diag([3.4e-3, 3.4e-3, 4.7e-3])  # paper, Section 7.1, about the COM
ARM_LENGTH_M = 0.21  # l in (3); RotorS arm_length 0.21 m as well
ROTOR_HEIGHT_M = 0.05  # rotor plane above the COM: RotorS rotor_offset_top = 0.05 m
ROTOR_RADIUS_M = 0.128  # RotorS radius_rotor = 0.128 m (10-inch propellers)
ROTOR_MASS_KG = 0.01  # RotorS mass_rotor = 0.01 kg (propeller only; the motors are in the frame)
ROTOR_BLADE_WIDTH_M = 0.02  # propeller modelled as a 2R x 0.02 x 0.004 m plank (own estimate)
ROTOR_BLADE_THICKNESS_M = 0.004

# Rotor numbering and positions of helper_rules.md / eq. (3): 1 back, 2 left, 3 front, 4 right.
# Spin seen from above: 1 and 3 counter-clockwise, 2 and 4 clockwise.
ROTORS = [
    ("rotor_1", (-ARM_LENGTH_M, 0.0, ROTOR_HEIGHT_M), "ccw"),
    ("rotor_2", (0.0, ARM_LENGTH_M, ROTOR_HEIGHT_M), "cw"),
    ("rotor_3", (ARM_LENGTH_M, 0.0, ROTOR_HEIGHT_M), "ccw"),
    ("rotor_4", (0.0, -ARM_LENGTH_M, ROTOR_HEIGHT_M), "cw"),
]

# Frame geometry (own design, proportions after photographs of the Pelican: a central tower of
# plates, four "+" arms, motors at the arm tips, a tall landing gear).
HUB_SIZE_M = (0.10, 0.10, 0.075)
HUB_CENTER_M = (0.0, 0.0, -0.0125)  # hub spans z = -0.05 .. +0.025
TOP_PLATE_SIZE_M = (0.13, 0.13, 0.004)
TOP_PLATE_CENTER_M = (0.0, 0.0, 0.027)
ARM_BEAM_SECTION_M = 0.014
ARM_BEAM_REACH_M = 0.225
MOTOR_RADIUS_M = 0.014
MOTOR_Z_RANGE_M = (0.007, 0.045)
LEG_TOP_M = 0.045  # legs start at the hub's bottom corners (±0.045, ±0.045, -0.05)
LEG_FOOT_M = 0.10  # and end at the feet (±0.10, ±0.10, FOOT_Z)
LEG_SECTION_M = 0.008
FOOT_RADIUS_M = 0.01
FOOT_Z_M = -0.18  # foot sphere centres; lowest point of the vehicle at z = -0.19
HUB_BOTTOM_Z_M = -0.05

# ---------------------------------------------------------------------------------------------
# Pendulum of case study B (paper, Section 7.2.2): "attached, through a hook, to the bottom of the
# quadrotor and far from the vertical axis of the vehicle of about 15 cm. The pendulum has a mass
# of about 0.15 kg and a length of 0.21 m." Hook behind the centre (under rotor 1's arm) so that
# the arm of pelican_arm_pendulum.urdf can work in front.
# ---------------------------------------------------------------------------------------------
HOOK_POSITION_M = (-0.15, 0.0, -0.03)
PENDULUM_LENGTH_M = 0.21  # hook to bob centre
PENDULUM_TOTAL_MASS_KG = 0.15
PENDULUM_GIMBAL_MASS_KG = 0.001  # tiny link between the two revolutes of the 2-DoF hook joint
PENDULUM_ROD_MASS_KG = 0.01
PENDULUM_BOB_MASS_KG = PENDULUM_TOTAL_MASS_KG - PENDULUM_GIMBAL_MASS_KG - PENDULUM_ROD_MASS_KG
PENDULUM_BOB_RADIUS_M = 0.02
PENDULUM_ROD_RADIUS_M = 0.002
PENDULUM_SWING_LIMIT_RAD = 1.4
# Viscous damping at the hook [N m s/rad]. The pendulum about the hook has I ≈ 6.3e-3 kg m² and
# m g d ≈ 0.30 N m/rad, so 0.002 N m s/rad is a damping ratio of about 0.02 (a few % decay per
# swing), a guess for a metal hook.
PENDULUM_DAMPING_NMS = 0.002

# ---------------------------------------------------------------------------------------------
# Arm: 3 revolute joints (shoulder yaw, shoulder pitch, elbow pitch) and a two-finger gripper,
# hanging under the hub; zero configuration = arm straight down, fingers closed.
# Servos: ROBOTIS Dynamixel, e-Manual https://emanual.robotis.com/docs/en/dxl/x/
#   XL430-W250-T: 57.2 g, 28.5 x 46.5 x 34 mm, stall 1.4 N m and no-load 57 rpm at 11.1 V
#                 (1.5 N m, 61 rpm at 12 V)                       .../x/xl430-w250/
#   XM430-W350-T: 82 g, 28.5 x 46.5 x 34 mm, stall 3.8 N m and no-load 43 rpm at 11.1 V
#                 (4.1 N m, 46 rpm at 12 V)                       .../x/xm430-w350/
# Supply: the Pelican's 3-cell LiPo, 11.1 V nominal, so the 11.1 V figures apply.
# Brackets, tubes and the palm are own estimates (aluminium/carbon parts of a few grams).
# ---------------------------------------------------------------------------------------------
XL430_MASS_KG = 0.0572
XM430_MASS_KG = 0.082
X430_SIZE_M = (0.0285, 0.0465, 0.034)  # W x H x D; the horn axis is along D
XL430_STALL_NM = 1.4
XL430_NO_LOAD_RADPS = 57.0 * 2.0 * math.pi / 60.0
XM430_STALL_NM = 3.8
XM430_NO_LOAD_RADPS = 43.0 * 2.0 * math.pi / 60.0
GRIPPER_PINION_RADIUS_M = 0.02  # one XL430 drives both finger racks through a 20 mm pinion
# Per finger: the stall torque is shared by the two racks, F = τ / (2 r); speed v = ω r.
FINGER_STALL_N = XL430_STALL_NM / (2.0 * GRIPPER_PINION_RADIUS_M)
FINGER_NO_LOAD_MPS = XL430_NO_LOAD_RADPS * GRIPPER_PINION_RADIUS_M

ARM_MOUNT_Z_M = HUB_BOTTOM_Z_M  # arm mount plate under the hub, on the vertical axis
ARM_MOUNT_PLATE = dict(size=(0.05, 0.05, 0.004), center=(0.0, 0.0, -0.002), mass=0.012)
JOINT1_Z_M = -0.040  # in arm_mount: below the plate and the yaw servo
LINK1_BRACKET = dict(size=(0.032, 0.040, 0.006), center=(0.0, 0.0, -0.003), mass=0.010)
JOINT2_Z_M = -0.030  # in arm_link_1: the XM430's horn axis
UPPER_ARM_LENGTH_M = 0.10  # joint 2 to joint 3
UPPER_ARM_TUBE = dict(size=(0.012, 0.036, UPPER_ARM_LENGTH_M - 0.03), mass=0.015)
FOREARM_TUBE = dict(size=(0.012, 0.020, 0.040), center=(0.0, 0.0, -0.020), mass=0.010)
GRIPPER_SERVO_CENTER_M = (0.0, 0.0, -0.057)
PALM = dict(size=(0.030, 0.080, 0.006), center=(0.0, 0.0, -0.0775), mass=0.012)
FINGER_JOINT_Z_M = -0.0805  # in arm_link_3: palm underside
FINGER = dict(size=(0.020, 0.006, 0.045), mass=0.008)
# Rubber domes on the pads' inner faces, the only points that touch a held object (collision
# geometry; their mass is within the finger's 8 g estimate): two on the left finger, 14 mm apart
# along x, one on the right finger midway between them, all 25 mm below the palm. Flat pads
# pressed on a box leave the rigid contact solver free to put each pad's whole force on one
# corner of its contact patch; when both land on the same corner nothing holds the box from
# turning about the pinch axis, and it pivots out of the grip as it lifts off the table
# (pick_and_place with flat 15 mm pads: 3.4 cm at 20 solver iterations). With the domes the
# right finger's force acts 7 mm from each of the left's, wherever the solver puts them, and
# friction holds the box against turning (as hexa_arm's, scripts/make_vehicles.py): the wider
# the domes, the further off its centre a box may be gripped (pick_and_place, box 5 mm off along
# x: 6.3 mm of drift with the domes 9 mm apart, 3.4 mm 14 mm apart).
FINGER_DOME = dict(radius=0.003, x=0.007, z=-0.025)
FINGER_DOME_APEX_M = 0.001  # closed, the apexes sit 1 mm from the middle: 2 mm apart
FINGER_PAD_RECESS_M = 0.002  # the domes stand 2 mm proud of the pad's face
FINGER_STROKE_M = 0.03  # each finger: 0 (touching) .. 0.03 m (60 mm opening)

JOINT_LIMITS = {
    "arm_joint_1": (-math.pi, math.pi),
    "arm_joint_2": (-1.75, 1.75),
    "arm_joint_3": (-2.0, 2.0),
}


# ---------------------------------------------------------------------------------------------
# Rigid-body helpers
# ---------------------------------------------------------------------------------------------
def box_inertia(mass, size):
    x, y, z = size
    return mass / 12.0 * np.diag([y * y + z * z, x * x + z * z, x * x + y * y])


def cylinder_z_inertia(mass, radius, length):
    lateral = mass * (3.0 * radius * radius + length * length) / 12.0
    return np.diag([lateral, lateral, 0.5 * mass * radius * radius])


def sphere_inertia(mass, radius):
    return np.eye(3) * 0.4 * mass * radius * radius


class Part:
    """A solid of known mass, centre and inertia about its own centre (link frame axes)."""

    def __init__(self, name, mass, center, inertia):
        self.name = name
        self.mass = float(mass)
        self.center = np.asarray(center, dtype=float)
        self.inertia = np.asarray(inertia, dtype=float)


def combine(parts):
    """Total mass, centre of mass and inertia about the centre of mass of rigidly joined parts."""
    mass = sum(p.mass for p in parts)
    com = sum(p.mass * p.center for p in parts) / mass
    inertia = np.zeros((3, 3))
    for p in parts:
        d = p.center - com
        inertia += p.inertia + p.mass * (d @ d * np.eye(3) - np.outer(d, d))
    return mass, com, inertia


def shift_inertia_to_com(mass, com, inertia_about_origin):
    """Inertia about the COM from the inertia about the origin (parallel-axis theorem)."""
    c = np.asarray(com, dtype=float)
    return inertia_about_origin - mass * (c @ c * np.eye(3) - np.outer(c, c))


def inertia_about_origin(parts):
    total = np.zeros((3, 3))
    for p in parts:
        d = p.center
        total += p.inertia + p.mass * (d @ d * np.eye(3) - np.outer(d, d))
    return total


def x430_box(horn_axis):
    """Size (x, y, z) of an X430 servo box whose horn axis points along horn_axis ('x'|'y'|'z')."""
    w, h, d = X430_SIZE_M
    return {"z": (h, w, d), "y": (w, d, h), "x": (d, h, w)}[horn_axis]
