# Bad-input case beside thrust_curve_not_quadratic.urdf.
rotor_defaults:
  drag_coeff_Nms2: 2.0e-7
  max_speed_radps: 1000.0
  thrust_curve: {speed_rpm: [1000, 4000, 7000, 10000], thrust_N: [1.0, 4.0, 7.0, 10.0]}
rotors:
  - {link: rotor_1, spin: ccw}
  - {link: rotor_2, spin: cw}
  - {link: rotor_3, spin: ccw}
  - {link: rotor_4, spin: cw}
