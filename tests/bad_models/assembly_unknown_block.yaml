# kind: unknown_block
model: tiny
engine: {cylinders: 1, bore: 86 mm, stroke: 86 mm}
operating_point: {speed: 2000 rpm}
assemblies:
  cyl:
    blocks:
      rod:
        type: conrod
        crank_radius: 43 mm
        length: 145 mm
        bore: 86 mm
        piston_mass: 450 g
        rod_mass: 550 g
        rod_cg_from_big_end: 40 mm
    connections:
      - rod.big_end_load -> big_end.load
