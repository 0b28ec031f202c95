# kind: invalid_value
model: tiny
engine: {cylinders: 1, bore: 86 mm, stroke: 86 mm}
simulation:
  tolerance: 2
operating_point: {speed: 2000 rpm}
blocks: {}
