# kind: parameter
model: tiny
engine: {cylinders: 1, bore: $a, stroke: 86 mm}
parameters:
  a: $b
  b: $a
operating_point: {speed: 2000 rpm}
blocks: {}
