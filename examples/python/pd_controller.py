"""A user's controller for aerowrench.Simulation: position PD with the estimator's force added
back, attitude PD, in the paper's frames (inertial z down, body z down, ZYX Euler angles; the
thrust u acts along -z_b). It returns (u [N], tau_B [N m]) for sim.step().

    m p'' = m g e3 - u R e3 + f_ext                  (the paper's translational dynamics)
    F = m (g e3 - a_d + kp e_p + kd e_v) + f_hat      (e_p = p - p_d, e_v = p' - p'_d)
    u = |F|, z_b,d = F/|F| -> roll, pitch for the reference yaw
    tau_B = I (kp_att e_eta - kd_att eta') - tau_hat  (small angles: body rates ~ Euler rates,
                                                       tau_hat in Euler coordinates ~ Σb)
f_hat and tau_hat are the estimator's (obs["estimate"]); use_estimate=False leaves them out.
"""

import numpy as np


class PDController:
    def __init__(self, mass_kg, inertia_B_kgm2, gravity_mps2, position_frequency_radps=2.0,
                 attitude_frequency_radps=12.0, damping_ratio=0.9, use_estimate=True):
        self.mass_kg = mass_kg
        self.inertia_B_kgm2 = np.asarray(inertia_B_kgm2)
        self.gravity_mps2 = gravity_mps2
        self.kp = position_frequency_radps**2
        self.kd = 2.0 * damping_ratio * position_frequency_radps
        self.kp_att = attitude_frequency_radps**2
        self.kd_att = 2.0 * damping_ratio * attitude_frequency_radps
        self.use_estimate = use_estimate

    @classmethod
    def for_simulation(cls, sim, **gains):
        return cls(sim.nominal_mass_kg, sim.nominal_inertia_B_kgm2, sim.gravity_mps2, **gains)

    def __call__(self, obs):
        s, ref = obs["sensed"], obs["reference"]
        e_p = s["p_I_m"] - ref["p_I_m"]
        e_v = s["p_dot_I_mps"] - ref["v_I_mps"]
        e3 = np.array([0.0, 0.0, 1.0])
        force = self.mass_kg * (self.gravity_mps2 * e3 - ref["a_I_mps2"] + self.kp * e_p +
                                self.kd * e_v)
        if self.use_estimate:
            force = force + obs["estimate"]["f_hat_I_N"]
        u = float(np.linalg.norm(force))
        b = force / u
        psi = ref["psi_rad"]
        c, si = np.cos(psi), np.sin(psi)
        b_yaw = np.array([c * b[0] + si * b[1], -si * b[0] + c * b[1], b[2]])  # Rz(-psi) b
        eta_d = np.array([np.arcsin(np.clip(-b_yaw[1], -1.0, 1.0)),
                          np.arctan2(b_yaw[0], b_yaw[2]), psi])
        e_eta = eta_d - s["eta_rad"]
        e_eta[2] = (e_eta[2] + np.pi) % (2.0 * np.pi) - np.pi
        tau = self.inertia_B_kgm2 @ (self.kp_att * e_eta - self.kd_att * s["eta_dot_radps"])
        if self.use_estimate:
            tau = tau - obs["estimate"]["tau_hat_eta_Nm"]
        return u, tau
