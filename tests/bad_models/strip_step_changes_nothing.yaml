# kind: strip
# strip
model: tiny
engine: {cylinders: 1, bore: 86 mm, stroke: 86 mm}
operating_point: {speed: 2000 rpm}
blocks:
  crank:
    type: crankshaft
    cylinders: 1
    firing_order: [1]
    crank_radius: 43 mm
strip:
  steps:
    - name: nothing
      description: a step that forgets to remove anything
