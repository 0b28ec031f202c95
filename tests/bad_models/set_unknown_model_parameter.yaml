# kind: override
# set: $broe=90mm
model: tiny
engine: {cylinders: 1, bore: $bore, stroke: 86 mm}
parameters:
  bore: 86 mm
operating_point: {speed: 2000 rpm}
blocks: {}
