title: a stiffness written as a force
masses:
  - {name: a, mass: 2 kg}
springs:
  - {between: [a, ground], stiffness: "2e5 N"}
