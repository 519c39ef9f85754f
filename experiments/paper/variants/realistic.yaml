# The reality-gap variant of the three case studies: the motion capture reaches the vehicle over
# WiFi, as in the paper (Section 7.1: the ground station relays the OptiTrack data). Applied to
# each case by `aerowrench paper` and reported beside the ideal runs in paper_table.md.
name: realistic
set:
  # Exposure to the vehicle's controller: 6-7 ms to a wired host (Qualisys' latency test at
  # ETH's Sensory-Motor Systems Lab, 200 Hz), ~25 ms on average end to end with a wireless
  # device in the loop (Comparative Latency Analysis of Optical and Inertial Motion Capture
  # Systems, NIME 2021); 20 ms between them.
  sensors.motion_capture.latency_s: 0.02
  # Arrival jitter and lost frames of a shared 2.4 GHz link: assumed (5 ms, 2 %), not measured;
  # both within the limits the gain check accepts with the default gains.
  sensors.motion_capture.jitter_s: 0.005
  sensors.motion_capture.drop_rate: 0.02
