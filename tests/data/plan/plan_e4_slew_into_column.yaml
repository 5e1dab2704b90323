# The E4 crane (included as shipped) next to a second crane's column, 16.5 m to port of its slew
# axis: slewing the load to port swings it through that column (planner_test: clearance).
include: ../../../scenes/e4_simple_crane.yaml
cranes:
  neighbour:
    base: [0 m, 16.5 m, 0 m]
    bodies:
      column:
        mass: 80 t
        cog: [0 m, 0 m, 6 m]
        shape: {cylinder: {radius: 1.5 m, length: 12 m, axis: z}, center: [0 m, 0 m, 6 m]}
plan:
  - name: lift
    set: {crane.luff: 45 deg, crane.hook_below_tip: 20 m, crane.slew: 0 deg}
  - name: slew-to-port
    set: {crane.slew: 90 deg}
