title: a spring end with a key of its own
bodies:
  - {name: car, mass: 1000, inertia: 810}
springs:
  - {between: [{body: car, offset: -1.0, side: left}, ground], stiffness: 18000}
  - {between: [{body: car, offset: 1.5}, ground], stiffness: 22000}
