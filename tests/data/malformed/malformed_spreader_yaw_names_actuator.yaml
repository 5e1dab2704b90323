# A spreader_yaw controller turns the bar by tugger winches, not by a crane actuator.
include: ../../../scenes/spreader_yaw_tuggers.yaml
cranes:
  crane:
    controllers:
      module_yaw: {actuator: hoist_ps}
