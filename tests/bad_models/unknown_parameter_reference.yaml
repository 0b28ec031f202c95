# kind: parameter
model: tiny
engine: {cylinders: 1, bore: 86 mm, stroke: 86 mm}
parameters:
  crank_radius: 43 mm
operating_point: {speed: 2000 rpm}
blocks:
  crank:
    type: crankshaft
    cylinders: 1
    firing_order: [1]
    crank_radius: $crank_radios
