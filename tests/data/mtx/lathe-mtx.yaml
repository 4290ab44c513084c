# The printed lathe matrices from Matrix Market files, as an FE export would
# give them: must reproduce cases/lathe-paper.yaml.
title: Lathe from Matrix Market files
matrices:
  labels: [headstock, toolpost, tailstock, bed, leg_left, leg_right]
  mass: {file: lathe-M.mtx}
  stiffness: {file: lathe-K.mtx}
  scale: {stiffness: 1.0e5}
damping: {ratio: 0.05}
excitation:
  speed_rpm: 1750
  forces: [{at: headstock, amplitude: 50}, {at: leg_left, amplitude: 20}, {at: leg_right, amplitude: 20}]
