title: a rotation's inertia written as a mass
masses:
  - {name: disc, kind: rotation, mass: "3 kg"}
springs:
  - {between: [disc, ground], stiffness: "500 N m/rad"}
