# The shipped spreader-yaw lift cut to two steps for the time domain: rig, then turn.
include: ../../../scenes/spreader_yaw_tuggers.yaml
plan:
  - name: rig
    set: {crane.slew: 0 deg, crane.luff: 55 deg, crane.hook_height: 18 m}
  - name: turn-to-port-20deg
    set: {crane.module_yaw: 20 deg}
