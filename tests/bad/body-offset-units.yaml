title: a lever arm given as a mass
bodies:
  - {name: car, mass: 1000, inertia: 810}
springs:
  - {between: [{body: car, offset: 1 kg}, ground], stiffness: 18000}
  - {between: [{body: car, offset: 1.5}, ground], stiffness: 22000}
