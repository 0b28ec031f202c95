# kind: algebraic_loop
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
    length: 145 mm
    bore: 86 mm
    piston_mass: 450 g
    rod_mass: 550 g
    rod_cg_from_big_end: 40 mm
  big_end:
    type: journal_bearing
    fidelity: revolute
    diameter: 48 mm
    width: 18 mm
    clearance: 22 um
    friction_coefficient: 0.002
connections:
  - crank.throw_angle[1] -> rod.throw_angle
  - crank.speed -> rod.crank_speed
  - rod.big_end_load -> big_end.load
  - big_end.load_magnitude -> rod.piston_friction
