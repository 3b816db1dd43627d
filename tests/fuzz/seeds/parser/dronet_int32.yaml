# PULP-DroNet v1 with one 32-bit accumulation per output (docs/arithmetic.md): the same
# graph, weights and files as dronet.yaml; only the arithmetic of conv and linear changes.
# On frame_22 the raw outputs are steering 192 and collision logit -6028.
extends: dronet.yaml
name: dronet_int32
mode: int32
