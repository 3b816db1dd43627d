# bad graph: extends unknown key
extends: ../dronet.yaml
name: bad
nodes: []
