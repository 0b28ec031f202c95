# kind: limit
model: tiny
engine: {cylinders: 1, bore: 86 mm, stroke: 86 mm}
simulation:
  step: 1e-300
operating_point: {speed: 2000 rpm}
blocks: {}
