title: a spring from a translation to a rotation
masses:
  - {name: cart, mass: 10}
  - {name: wheel, kind: rotation, mass: 0.2}
springs:
  - {between: [cart, ground], stiffness: 1000}
  - {between: [cart, wheel], stiffness: 500}
