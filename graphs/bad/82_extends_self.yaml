# A graph extending itself.
extends: 82_extends_self.yaml
name: self
