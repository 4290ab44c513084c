title: a modal case with a response reference value
masses:
  - {name: a, mass: 10}
springs:
  - {between: [a, ground], stiffness: 1.0e4}
reference:
  values:
    - {quantity: natural_frequency, mode: 1, value: 31.6228}
    - {quantity: amplitude, dof: a, value: 1.0e-3}
