# Fifteen masses with two dashpots: its sensitivity table splits across a page
# with its last rows and note at the bottom (the note once ran into the footer).
title: Fifteen-mass chain with dashpots
masses:
  - {name: m1, mass: 2.0}
  - {name: m2, mass: 2.1}
  - {name: m3, mass: 2.2}
  - {name: m4, mass: 2.3}
  - {name: m5, mass: 2.4}
  - {name: m6, mass: 2.5}
  - {name: m7, mass: 2.6}
  - {name: m8, mass: 2.7}
  - {name: m9, mass: 2.8}
  - {name: m10, mass: 2.9}
  - {name: m11, mass: 3.0}
  - {name: m12, mass: 3.1}
  - {name: m13, mass: 3.2}
  - {name: m14, mass: 3.3}
  - {name: m15, mass: 3.4}
springs:
  - {between: [m1, ground], stiffness: 4000, damping: 3}
  - {between: [m1, m2], stiffness: 3900}
  - {between: [m2, m3], stiffness: 3800}
  - {between: [m3, m4], stiffness: 3700}
  - {between: [m4, m5], stiffness: 3600}
  - {between: [m5, m6], stiffness: 3500}
  - {between: [m6, m7], stiffness: 3400}
  - {between: [m7, m8], stiffness: 3300}
  - {between: [m8, m9], stiffness: 3200, damping: 2}
  - {between: [m9, m10], stiffness: 3100}
  - {between: [m10, m11], stiffness: 3000}
  - {between: [m11, m12], stiffness: 2900}
  - {between: [m12, m13], stiffness: 2800}
  - {between: [m13, m14], stiffness: 2700}
  - {between: [m14, m15], stiffness: 2600}
excitation:
  frequency_hz: 2.5
  forces: [{at: m15, amplitude: 10}]
