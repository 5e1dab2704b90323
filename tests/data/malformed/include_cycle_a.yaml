# Included by malformed_include_cycle.yaml; includes include_cycle_b.yaml, which includes
# this file again.
include: include_cycle_b.yaml
