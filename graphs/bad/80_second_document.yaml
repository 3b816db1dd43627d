# A graph file holds one YAML document: a second one is an error, not ignored.
name: first
---
name: second
