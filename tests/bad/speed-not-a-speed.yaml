title: speed in a unit of length
masses:
  - {name: a, mass: 2}
springs:
  - {between: [a, ground], stiffness: 1000}
excitation:
  speed: 1750 m
  forces:
    - {at: a, amplitude: 1}
