# Where the loop as flown stops being passive (docs/passivity.md): the estimator's bandwidth
# omega_n (all six components) against the compute delay d, on case study A's circle, with
# compensation on and off. The gains are held at the realizable set (a gain given explicitly
# turns off the fitting of docs/scenario.md "controller", so every run flies the same gains) and
# flown even where the gain check fails. The summary metric is passivity_residual_ratio, the
# energy the implementation injected (the balance residual) over the energy the controller
# dissipated: >= 1, the loop as flown is not passive (runs diverge from about 0.6: the saturation
# and lag they drive add energy through the ports; measured numbers in docs/passivity.md).
# 4 x 4 x 2 = 32 runs of 15 s (2 s with --jobs 2).
#   aerowrench batch experiments/sweeps/passivity_bandwidth_delay.yaml --out out/passivity
#   aerowrench report out/passivity
name: passivity_bandwidth_delay
description: Estimator omega_n against compute delay on case A, passivity of the loop as flown
base: ../paper/case_a_circle.yaml
write_logs: false
set:
  controller.allow_unstable_gains: true
  controller.attitude.coupling_per_s: 2.0
  duration_s: 15
  metrics.from_segment: reach  # from t = 0, so that a run that diverges has its balance up to then
axes:
  - key: estimator.natural_frequency_radps
    values: [3, 7, 15, 30]
  - key: runtime.delay_periods
    values: [0, 1, 2, 3]
compensation: [true, false]
