title: a DOF of an unknown kind
masses:
  - {name: a, kind: twist, mass: 1}
springs:
  - {between: [a, ground], stiffness: 1000}
