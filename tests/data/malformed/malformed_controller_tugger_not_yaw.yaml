# Only a spreader_yaw controller drives tugger winches.
include: ../../../scenes/spreader_yaw_tuggers.yaml
cranes:
  crane:
    controllers:
      hook_height: {tugger: tugger_aft}
