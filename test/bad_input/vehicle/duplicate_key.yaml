# Bad-input case beside duplicate_key.urdf: rotor 2's spin is given twice (yaml-cpp keeps one).
rotor_defaults: {thrust_coeff_Ns2: 1.0e-5, drag_coeff_Nms2: 2.0e-7, max_speed_radps: 1000.0}
rotors:
  - {link: rotor_1, spin: ccw}
  - {link: rotor_2, spin: cw, spin: ccw}
  - {link: rotor_3, spin: ccw}
  - {link: rotor_4, spin: cw}
