# A scenario that names no hexapod: once an internal error (invalid node), exit 1.
schema_version: 1
kind: stiffness
parameters: {}
