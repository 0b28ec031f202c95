# kind: missing_key
model: tiny
operating_point: {speed: 2000 rpm}
blocks: {}
