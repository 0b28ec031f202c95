# kind: invalid_value
model: tiny
engine:
  cylinders: 0
  bore: 86 mm
  stroke: 86 mm
operating_point: {speed: 2000 rpm}
blocks: {}
