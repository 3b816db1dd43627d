# bad graph: empty nodes
name: bad
input: {name: x, shape: [2, 8, 8], frac: 8}
nodes: []
