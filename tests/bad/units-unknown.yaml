title: a display unit udunits2 does not know
units: {force: kipz}
masses:
  - {name: a, mass: 2}
springs:
  - {between: [a, ground], stiffness: 1000}
