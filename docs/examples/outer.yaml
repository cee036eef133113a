# outer.yaml
parameters: {g: 3}
blocks:
  src: {type: constant, value: 1}
  first: {type: subsystem, file: affine.yaml, gain: $g}    # sets affine's `gain`
wires:
  - src.y -> first.u
log: {signals: [first.y, first.scale.y]}
