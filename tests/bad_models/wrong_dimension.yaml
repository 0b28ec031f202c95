# kind: invalid_value
model: tiny
engine: {cylinders: 1, bore: 86 mm, stroke: 86 mm}
operating_point: {speed: 2000 rpm}
blocks:
  cylinder:
    type: cylinder
    bore: 131 kg
    stroke: 86 mm
    compression_ratio: 10.5
    rod_length: 145 mm
