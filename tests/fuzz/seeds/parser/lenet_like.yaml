# A LeNet-like classifier on a 28x28 grey image, synthetic parameters, one 32-bit
# accumulation per output (int32 mode) throughout.
name: lenet_like
mode: int32
input: {name: image, shape: [1, 28, 28], frac: 8}
nodes:
  - name: conv1
    inputs: [image]
    output: {name: c1, frac: 11}
    prologue: [set_bias]
    body: [conv: {k: 5, out: 6}]
    epilogue: [relu, max_pool: {k: 2}]
    weights: {synthetic: {seed: 1}, frac: 12}
    bias: {synthetic: {seed: 2}, frac: 11}
  - name: conv2
    inputs: [c1]
    output: {name: c2, frac: 11}
    prologue: [set_bias]
    body: [conv: {k: 5, out: 16}]
    epilogue: [max_pool: {k: 2}, relu]
    weights: {synthetic: {seed: 3}, frac: 14}
    bias: {synthetic: {seed: 4}, frac: 11}
  - name: fc1
    inputs: [c2]
    output: {name: f1, frac: 11}
    body: [linear: {out: 84}]
    weights: {synthetic: {seed: 5}, frac: 14}
    bias: {synthetic: {seed: 6}, frac: 11}
  - name: relu
    inputs: [f1]
    output: r1
    body: [relu]
  - name: fc2
    inputs: [r1]
    output: {name: scores, frac: 11}
    body: [linear: {out: 10}]
    weights: {synthetic: {seed: 7}, frac: 14}
    bias: {synthetic: {seed: 8}, frac: 11}
