title: a display unit for a quantity that has none
units: {colour: red}
masses:
  - {name: a, mass: 2}
springs:
  - {between: [a, ground], stiffness: 1000}
