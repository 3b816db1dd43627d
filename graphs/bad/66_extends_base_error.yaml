# bad graph: extends base error
extends: 37_frac_too_large.yaml
name: bad
