title: speed without its unit
masses:
  - {name: a, mass: 2}
springs:
  - {between: [a, ground], stiffness: 1000}
excitation:
  speed: 1750
  forces:
    - {at: a, amplitude: 1}
