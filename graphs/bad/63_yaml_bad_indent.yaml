# bad graph: yaml bad indent
name: bad
  input: x
