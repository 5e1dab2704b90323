# The E4 crane of scenes/e4_simple_crane.yaml with a second plan step: a 30 deg slew to port at
# the slewing gear's constant 0.5 deg/s (60 s), then a 2 s wait.
include: ../../../scenes/e4_simple_crane.yaml
plan:
  - name: lift
    set:
      crane.luff: 45 deg
      crane.hook_below_tip: 20 m
      crane.slew: 0 deg
  - name: slew
    set:
      crane.slew: 30 deg
    wait: 2 s
