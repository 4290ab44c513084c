title: an unbalance on a rotation
masses:
  - {name: disc, kind: rotation, mass: 0.5}
springs:
  - {between: [disc, ground], stiffness: 800}
excitation:
  speed_rpm: 600
  forces:
    - {at: disc, unbalance: 0.01}
