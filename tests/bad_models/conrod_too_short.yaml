# kind: build
model: tiny
engine: {cylinders: 1, bore: 86 mm, stroke: 86 mm}
operating_point: {speed: 2000 rpm}
blocks:
  crank:
    type: crankshaft
    cylinders: 1
    firing_order: [1]
    crank_radius: 43 mm
  rod:
    type: conrod
    crank_radius: 43 mm
    length: 40 mm
    bore: 86 mm
    piston_mass: 450 g
    rod_mass: 550 g
    rod_cg_from_big_end: 40 mm
connections:
  - crank.throw_angle[1] -> rod.throw_angle
  - crank.speed -> rod.crank_speed
