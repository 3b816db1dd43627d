# An 'extends' cycle is named once, with the chain of files.
extends: 81_extends_cycle_b.yaml
name: a
