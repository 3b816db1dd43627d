# bad graph: extends missing base
extends: no_such_graph.yaml
name: bad
