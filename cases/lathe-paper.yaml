# The lathe of Munde et al., "Vibration Analysis of Lathe Machine Tool", with the
# mass and stiffness matrices exactly as the paper prints them (K x 10^5 N/m).
# Expected: omega = 41.8694, 63.2456 (x4), 149.1541 rad/s, as printed.
# Note that the printed K44 = 20e5 is not k1+...+k5 = 14e5 of the stated springs;
# cases/lathe.yaml assembles the machine from the springs instead.
title: Lathe machine tool, six lumped masses (matrices as printed)
description: >
  Head stock, tool post and tail stock sit on the bed through springs k1..k3;
  the bed stands on two legs (k4, k5) which stand on the floor (k6, k7).
  A 1750 rpm motor drives the head stock; the legs feel floor vibration.
source: K. H. Munde, G. E. Kondhalkar, D. P. Kamble, M. P. Kumbhare, S. S. Ahirrao,
  Vibration Analysis of Lathe Machine Tool, Anantrao Pawar College of Engineering and Research, Pune
matrices:
  labels: [headstock, toolpost, tailstock, bed, leg_left, leg_right]
  mass: [50, 25, 25, 100, 200, 200]
  stiffness:
    - [ 2,  0,  0, -2,  0,  0]
    - [ 0,  1,  0, -1,  0,  0]
    - [ 0,  0,  1, -1,  0,  0]
    - [-2, -1, -1, 20, -5, -5]
    - [ 0,  0,  0, -5,  8,  0]
    - [ 0,  0,  0, -5,  0,  8]
  scale: {stiffness: 1.0e5}
damping:
  ratio: 0.05
excitation:
  speed_rpm: 1750
  forces:
    - {at: headstock, amplitude: 50}
    - {at: leg_left, amplitude: 20}
    - {at: leg_right, amplitude: 20}
analysis:
  time: {start: 0, end: 0.2, samples: 2000}
