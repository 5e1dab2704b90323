# The actuators of one controller move together by one value: a winch and a joint drive cannot.
include: ../../../scenes/spreader_yaw_tuggers.yaml
cranes:
  crane:
    controllers:
      both: {type: actuator, actuators: [hoist_ps, luff_drive]}
