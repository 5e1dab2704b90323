# The tandem lift with one slew controller on both cranes' slewing gears: it sets each of them
# to the commanded angle, as the scene's two controllers do when given the same angle.
include: ../../../scenes/tandem_heavy_lift.yaml
cranes:
  aft:
    controllers:
      both_slew: {type: slew_angle, actuators: [slew_gear, fwd.slew_gear]}
plan:
  - name: rig-at-the-quay
    set:
      aft.both_slew: 90 deg
      aft.luff: 70 deg
      fwd.luff: 70 deg
      aft.hook_height: 14 m
      fwd.hook_height: 14 m
  - name: hoist-clear-of-the-coaming
    set: {aft.hook_height: 26 m, fwd.hook_height: 26 m}
  - name: slew-inboard-halfway
    set: {aft.both_slew: 120 deg}
