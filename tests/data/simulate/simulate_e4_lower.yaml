# The E4 crane of scenes/e4_simple_crane.yaml with a second plan step: the hook lowered 2 m
# below the jib tip (18 m -> 20 m), a pure hoist move at the winch's constant 0.3 m/s.
# (It starts at 18 m: lowered to 22 m, the payload would clash with the hull, a clearance that
# `solve` and `simulate` both fail.)
include: ../../../scenes/e4_simple_crane.yaml
plan:
  - name: lift
    set:
      crane.luff: 45 deg
      crane.hook_below_tip: 18 m
      crane.slew: 0 deg
  - name: lower
    set:
      crane.hook_below_tip: 20 m
