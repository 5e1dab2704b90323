# Each actuator of a controller is named once.
include: ../../../scenes/spreader_yaw_tuggers.yaml
cranes:
  crane:
    controllers:
      hook_height: {actuators: [hoist_ps, hoist_sb, hoist_ps]}
