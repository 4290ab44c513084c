title: a lever arm on a point mass
masses:
  - {name: wheel, mass: 40}
springs:
  - {between: [{body: wheel, offset: 0.3}, ground], stiffness: 160000}
