# kind: type_not_first
model: tiny
engine: {cylinders: 1, bore: 86 mm, stroke: 86 mm}
operating_point: {speed: 2000 rpm}
blocks:
  skirt:
    bore: 86 mm
    skirt_length: 40 mm
    clearance: 20 um
