# kind: limit
model: tiny
engine: {cylinders: 1, bore: 86 mm, stroke: 86 mm}
simulation:
  threads: 4000000000
operating_point: {speed: 2000 rpm}
blocks: {}
