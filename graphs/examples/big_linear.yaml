# A linear layer whose weights are larger than L2, synthetic parameters: 4096 inputs x 128
# outputs, 1 MB of Fixed16 weights. It runs only with `--stream`: the weights come from L3
# in chunks of whole output tiles into two L2 slots, the next chunk arriving while the
# cluster works on the current one.
name: big_linear
input: {name: x, shape: [256, 4, 4], frac: 10}
nodes:
  - name: fc
    inputs: [x]
    output: {name: y, frac: 8}
    body: [linear: {out: 128}]
    weights: {synthetic: {seed: 3, range: [-256, 255]}, frac: 14}
    bias: {synthetic: {seed: 4, range: [-256, 255]}, frac: 8}
outputs: [y]
