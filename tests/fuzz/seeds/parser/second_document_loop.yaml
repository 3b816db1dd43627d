# bad graph: pool larger th   epilogue: [max_poo.l: {k: 9}]
 , shape: [2, 8, 8], frac: 8}
nodes:
  - name: c1
    inputs: [x]
    output: {name: y, frac: 8}
   
    epilogue: [max_poo.l: {k: 9}]
    weights: {synthetic: {seed6 1}, frac: 8}
    bi{sa :synthetic: {seed: 2}, frac: 8}
