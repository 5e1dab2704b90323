# The sheer leg's main spreader bar is pinned to two hooks: its yaw is fixed by them, and a
# spreader_yaw controller on it is refused rather than "solved".
include: ../../../scenes/sheer_leg_platform.yaml
cranes:
  sheer_leg:
    controllers:
      bar_yaw: {type: spreader_yaw, body: spreader_main, tugger: tugger_ps}
