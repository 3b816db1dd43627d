# An Inception-style block with synthetic parameters, for concat by placement: the branches
# write their outputs straight into their slices of the concat's buffer (cat), cat is itself
# a slice of cat2 (nested), and the stem's output s is read both by the branches and by cat2.
# The first concat takes the network input, which it copies (an input that cannot be placed).
name: inception_concat
input: {name: x, shape: [3, 16, 16], frac: 10}
nodes:
  - name: pos
    inputs: [x]
    output: xr
    body: [relu]
  - name: widen
    inputs: [x, xr]
    output: xc
    body: [concat]
  - name: stem
    inputs: [xc]
    output: {name: s, frac: 10}
    prologue: [set_bias]
    body: [conv: {k: 3, stride: 2, pad: 1, out: 8}]
    epilogue: [relu]
    weights: {synthetic: {seed: 31}, frac: 12}
    bias: {synthetic: {seed: 32}, frac: 10}
  - name: b1
    inputs: [s]
    output: {name: b1, frac: 10}
    body: [conv: {k: 1, stride: 1, pad: 0, out: 4}]
    epilogue: [relu]
    weights: {synthetic: {seed: 33}, frac: 12}
  - name: b3
    inputs: [s]
    output: {name: b3, frac: 10}
    prologue: [set_bias]
    body: [conv: {k: 3, stride: 1, pad: 1, out: 6}]
    epilogue: [relu]
    weights: {synthetic: {seed: 34}, frac: 12}
    bias: {synthetic: {seed: 35}, frac: 10}
  - name: bp
    inputs: [s]
    output: bp
    body: [max_pool: {k: 2, stride: 2}]
  - name: bpr
    inputs: [b1]
    output: b1r
    body: [relu]
  - name: cat
    inputs: [b1r, b3]
    output: cat
    body: [concat]
  - name: cat2
    inputs: [cat, s]
    output: cat2
    body: [concat]
  - name: head
    inputs: [cat2]
    output: {name: h, frac: 10}
    body: [conv: {k: 3, stride: 2, pad: 1, out: 8}]
    epilogue: [relu]
    weights: {synthetic: {seed: 36}, frac: 12}
  - name: join
    inputs: [h, bp]
    output: out
    body: [concat]
