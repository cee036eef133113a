# affine.yaml: y = gain u + offset
parameters: {gain: 2.0, offset: 0.5}
blocks:
  scale: {type: gain, k: $gain}
  shift: {type: constant, value: $offset}
  add:   {type: sum}
inputs:
  u: scale.u          # an input may feed several inner ports: u: [a.u, b.u]
outputs:
  y: add.y
wires:
  - scale.y -> add.u1
  - shift.y -> add.u2
