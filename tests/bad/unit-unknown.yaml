title: a mass in a unit udunits2 does not know
masses:
  - {name: a, mass: 2 kgg}
springs:
  - {between: [a, ground], stiffness: 1000}
