title: a display length in a unit of force
units: {length: lbf}
masses:
  - {name: a, mass: 2}
springs:
  - {between: [a, ground], stiffness: 1000}
