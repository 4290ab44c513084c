# yaml-language-server: $schema=../docs/case.schema.json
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
reference:
  source: Munde et al., Vibration Analysis of Lathe Machine Tool (printed values)
  # The paper prints its modal matrix to 3-4 significant digits and computes
  # with rounded values, hence 0.5 %; its frequencies carry 6 digits.
  tolerance: 5.0e-3
  overlay: true          # draw the response as printed over the exact one
  values:
    # natural frequencies, rad/s ("d = omega_n")
    - {quantity: natural_frequency, mode: 1, value: 41.8694, tolerance: 1.0e-5}
    - {quantity: natural_frequency, mode: 2, value: 63.2456, tolerance: 1.0e-5}
    - {quantity: natural_frequency, mode: 3, value: 63.2456, tolerance: 1.0e-5}
    - {quantity: natural_frequency, mode: 4, value: 63.2456, tolerance: 1.0e-5}
    - {quantity: natural_frequency, mode: 5, value: 63.2456, tolerance: 1.0e-5}
    - {quantity: natural_frequency, mode: 6, value: 149.1541, tolerance: 1.0e-5}
    # the modal matrix [X] as printed: row = mass, column = mode
    - {quantity: mode_shape, mode: 1, dof: headstock, value: -0.589}
    - {quantity: mode_shape, mode: 2, dof: headstock, value: 0.03080}
    - {quantity: mode_shape, mode: 3, dof: headstock, value: 0.09020}
    - {quantity: mode_shape, mode: 4, dof: headstock, value: -0.0695}
    - {quantity: mode_shape, mode: 5, dof: headstock, value: -0.04670}
    - {quantity: mode_shape, mode: 6, dof: headstock, value: 0.02070}
    - {quantity: mode_shape, mode: 1, dof: toolpost, value: -0.05890}
    - {quantity: mode_shape, mode: 2, dof: toolpost, value: 0.1100}
    - {quantity: mode_shape, mode: 3, dof: toolpost, value: -0.1407}
    - {quantity: mode_shape, mode: 4, dof: toolpost, value: -0.0567}
    - {quantity: mode_shape, mode: 5, dof: toolpost, value: -0.0313}
    - {quantity: mode_shape, mode: 6, dof: toolpost, value: 0.0207}
    - {quantity: mode_shape, mode: 1, dof: tailstock, value: -0.0589}
    - {quantity: mode_shape, mode: 2, dof: tailstock, value: -0.1604}
    - {quantity: mode_shape, mode: 3, dof: tailstock, value: -0.00620}
    - {quantity: mode_shape, mode: 4, dof: tailstock, value: -0.0567}
    - {quantity: mode_shape, mode: 5, dof: tailstock, value: -0.05676}
    - {quantity: mode_shape, mode: 6, dof: tailstock, value: 0.0207}
    - {quantity: mode_shape, mode: 1, dof: bed, value: -0.0331}
    - {quantity: mode_shape, mode: 2, dof: bed, value: 0}
    - {quantity: mode_shape, mode: 3, dof: bed, value: 0}
    - {quantity: mode_shape, mode: 4, dof: bed, value: 0}
    - {quantity: mode_shape, mode: 5, dof: bed, value: 0}
    - {quantity: mode_shape, mode: 6, dof: bed, value: -0.0944}
    - {quantity: mode_shape, mode: 1, dof: leg_left, value: -0.0368}
    - {quantity: mode_shape, mode: 2, dof: leg_left, value: -0.0051}
    - {quantity: mode_shape, mode: 3, dof: leg_left, value: 0.0019}
    - {quantity: mode_shape, mode: 4, dof: leg_left, value: -0.0040}
    - {quantity: mode_shape, mode: 5, dof: leg_left, value: 0.586}
    - {quantity: mode_shape, mode: 6, dof: leg_left, value: 0.01290}
    - {quantity: mode_shape, mode: 1, dof: leg_right, value: -0.0368}
    - {quantity: mode_shape, mode: 2, dof: leg_right, value: 0.0029}
    - {quantity: mode_shape, mode: 3, dof: leg_right, value: 0.0026}
    - {quantity: mode_shape, mode: 4, dof: leg_right, value: 0.545}
    - {quantity: mode_shape, mode: 5, dof: leg_right, value: -0.0221}
    - {quantity: mode_shape, mode: 6, dof: leg_right, value: 0.0129}
    # generalized forces Q_i0, N/sqrt(kg)
    - {quantity: modal_force, mode: 1, value: 4.4209}
    - {quantity: modal_force, mode: 2, value: -5.2983}
    - {quantity: modal_force, mode: 3, value: -0.04784}
    - {quantity: modal_force, mode: 4, value: 1.8270}
    - {quantity: modal_force, mode: 5, value: 0.6403}
    - {quantity: modal_force, mode: 6, value: 1.5514}
    # modal amplitudes q_i0
    - {quantity: modal_amplitude, mode: 1, value: 1.385e-4}
    - {quantity: modal_amplitude, mode: 2, value: -1.788e-4}
    - {quantity: modal_amplitude, mode: 3, value: -1.6157e-5}
    - {quantity: modal_amplitude, mode: 4, value: 6.1707e-5}
    - {quantity: modal_amplitude, mode: 5, value: 2.1626e-5}
    - {quantity: modal_amplitude, mode: 6, value: 1.3302e-4}
    # phase lags phi_i as printed
    - {quantity: modal_phase, mode: 1, value: -1.412}
    - {quantity: modal_phase, mode: 2, value: -2.243}
    - {quantity: modal_phase, mode: 3, value: -2.243}
    - {quantity: modal_phase, mode: 4, value: -2.243}
    - {quantity: modal_phase, mode: 5, value: -2.243}
    - {quantity: modal_phase, mode: 6, value: -13.555}
