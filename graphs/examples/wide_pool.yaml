# A conv with a fused max-pool over 128 input channels, synthetic parameters: a tile holding
# every input channel of even one pooled row (128 x 4 rows x 40 columns) is larger than L1,
# so the tiler splits the input channels (K_in) and keeps the tile's conv state in an L1
# accumulator until the last K_in tile pools it. `--mode per_input_channel` takes the same
# path (the int16 state instead of the int32 sums).
name: wide_pool
mode: int32
input: {name: x, shape: [128, 24, 40], frac: 10}
nodes:
  - name: conv
    inputs: [x]
    output: {name: c, frac: 10}
    prologue: [set_bias]
    body: [conv: {k: 3, stride: 1, pad: 1, out: 32}]
    epilogue: [relu, max_pool: {k: 2, stride: 2}]
    weights: {synthetic: {seed: 1, range: [-256, 255]}, frac: 14}
    bias: {synthetic: {seed: 2, range: [-256, 255]}, frac: 10}
outputs: [c]
