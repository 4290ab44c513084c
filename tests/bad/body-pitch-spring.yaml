title: a spring from a body's pitch to a translation
bodies:
  - {name: car, mass: 1000, inertia: 810}
masses:
  - {name: seat, mass: 80}
springs:
  - {between: [{body: car, offset: -1.0}, ground], stiffness: 18000}
  - {between: [{body: car, offset: 1.5}, ground], stiffness: 22000}
  - {between: [seat, car_pitch], stiffness: 5000}
