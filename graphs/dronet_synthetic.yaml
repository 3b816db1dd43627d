# PULP-DroNet v1's topology and Q formats with synthetic parameters, for runs without the
# release's weight files: node i's weights use seed 1 + 2i, its bias seed 2 + 2i.
extends: dronet.yaml
name: dronet_synthetic
synthetic: {seed: 1, range: [-256, 255]}
