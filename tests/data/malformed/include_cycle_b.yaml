# Part of the include cycle of malformed_include_cycle.yaml.
crane:
  base: [0 m, 0 m, 0 m]
include: include_cycle_a.yaml
