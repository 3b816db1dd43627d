# The other half of 81_extends_cycle_a.yaml's cycle.
extends: 81_extends_cycle_a.yaml
name: b
