# kind: limit
model: tiny
engine: {cylinders: 256, bore: 86 mm, stroke: 86 mm}
operating_point: {speed: 2000 rpm}
blocks: {}
assemblies:
  cyl:
    blocks:
      main: {type: journal_bearing, count: 256, fidelity: revolute, diameter: 55 mm, width: 20 mm, clearance: 25 um}
