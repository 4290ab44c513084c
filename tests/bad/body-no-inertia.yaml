title: a rigid body without inertia
bodies:
  - {name: car, mass: 1000}
springs:
  - {between: [{body: car, offset: -1.0}, ground], stiffness: 18000}
  - {between: [{body: car, offset: 1.5}, ground], stiffness: 22000}
