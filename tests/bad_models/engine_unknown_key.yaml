# kind: unknown_parameter
model: tiny
engine:
  cylinders: 1
  bore: 86 mm
  stroke: 86 mm
  strokess: 4
operating_point: {speed: 2000 rpm}
blocks: {}
