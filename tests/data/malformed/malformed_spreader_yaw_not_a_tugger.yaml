# A spreader_yaw controller drives tuggers; a sling is none.
include: ../../../scenes/spreader_yaw_tuggers.yaml
cranes:
  crane:
    controllers:
      module_yaw: {tugger: sling_fwd}
