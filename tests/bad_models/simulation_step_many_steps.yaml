# kind: limit
model: tiny
engine: {cylinders: 1, bore: 86 mm, stroke: 86 mm}
simulation:
  step: 1e-7 deg
operating_point: {speed: 2000 rpm}
blocks: {}
