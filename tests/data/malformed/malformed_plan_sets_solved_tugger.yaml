# From the step that sets the yaw on, statics solves tugger_aft's tension: a step that also sets
# it by hand is refused (before that step it may be set).
include: ../../../scenes/spreader_yaw_tuggers.yaml
plan:
  - name: rig
    set: {crane.slew: 0 deg, crane.luff: 55 deg, crane.hook_height: 18 m}
    tuggers: {tugger_aft: 60 kN}
  - name: turn
    set: {crane.module_yaw: 10 deg}
  - name: pull-harder
    tuggers: {tugger_fwd: 80 kN, tugger_aft: 80 kN}
