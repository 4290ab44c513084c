title: a force off the centre of a point mass
masses:
  - {name: wheel, mass: 40}
springs:
  - {between: [wheel, ground], stiffness: 160000}
excitation:
  frequency_hz: 2
  forces:
    - {at: wheel, offset: 0.3, amplitude: 100}
