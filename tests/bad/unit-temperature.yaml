title: a floor motion in a unit of temperature
masses:
  - {name: a, mass: 2}
springs:
  - {between: [a, ground], stiffness: 1000}
excitation:
  speed_rpm: 600
  base: {displacement: "3 degC"}
