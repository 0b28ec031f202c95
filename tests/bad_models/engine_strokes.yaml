# kind: invalid_value
model: tiny
engine:
  cylinders: 1
  bore: 86 mm
  stroke: 86 mm
  strokes: 3
operating_point: {speed: 2000 rpm}
blocks: {}
