# bad graph: not a map
- name: bad
- nodes: []
