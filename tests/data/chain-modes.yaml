title: a 20-mass chain, the lowest 5 modes (fuzz seed and example)
masses:
  - {name: m1, mass: 1.4869}
  - {name: m2, mass: 1.8680}
  - {name: m3, mass: 1.5926}
  - {name: m4, mass: 1.2147}
  - {name: m5, mass: 1.0102}
  - {name: m6, mass: 1.5148}
  - {name: m7, mass: 1.9959}
  - {name: m8, mass: 1.0319}
  - {name: m9, mass: 1.6016}
  - {name: m10, mass: 1.0553}
  - {name: m11, mass: 1.5268}
  - {name: m12, mass: 1.0894}
  - {name: m13, mass: 1.7644}
  - {name: m14, mass: 1.8155}
  - {name: m15, mass: 1.8890}
  - {name: m16, mass: 1.1639}
  - {name: m17, mass: 1.2155}
  - {name: m18, mass: 1.7877}
  - {name: m19, mass: 1.7887}
  - {name: m20, mass: 1.0666}
springs:
  - {name: k1, between: [m1, ground], stiffness: 14325.4}
  - {name: k2, between: [m1, m2], stiffness: 10533.8}
  - {name: k3, between: [m2, m3], stiffness: 13409.3}
  - {name: k4, between: [m3, m4], stiffness: 15098.4}
  - {name: k5, between: [m4, m5], stiffness: 10160.2}
  - {name: k6, between: [m5, m6], stiffness: 12613.7}
  - {name: k7, between: [m6, m7], stiffness: 13637.0}
  - {name: k8, between: [m7, m8], stiffness: 17594.2}
  - {name: k9, between: [m8, m9], stiffness: 10359.2}
  - {name: k10, between: [m9, m10], stiffness: 10724.1}
  - {name: k11, between: [m10, m11], stiffness: 11815.5}
  - {name: k12, between: [m11, m12], stiffness: 15228.3}
  - {name: k13, between: [m12, m13], stiffness: 19403.8}
  - {name: k14, between: [m13, m14], stiffness: 17741.4}
  - {name: k15, between: [m14, m15], stiffness: 17375.4}
  - {name: k16, between: [m15, m16], stiffness: 19506.1}
  - {name: k17, between: [m16, m17], stiffness: 12889.6}
  - {name: k18, between: [m17, m18], stiffness: 17334.9}
  - {name: k19, between: [m18, m19], stiffness: 19825.4}
  - {name: k20, between: [m19, m20], stiffness: 18905.3}
damping: {ratio: 0.02}
excitation:
  speed_rpm: 600
  forces: [{at: m1, amplitude: 10}]
analysis:
  modes: 5
