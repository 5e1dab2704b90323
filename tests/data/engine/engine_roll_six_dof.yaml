# SceneWorld fixture: a 6 t box (4 m x 2 m x 1 m, COG off its origin, turned off the vessel
# axes) on a sling that the test takes off, so that it flies free while the vessel moves in all
# six DOF at once (engine_roll_six_dof.csv).
liftplan: 1
name: engine roll fixture, free flight in six-DOF vessel motion
vessel:
  vertices: {top: [0 m, 0 m, 40 m]}
  motion: {file: engine_roll_six_dof.csv}
loads:
  load:
    parent: vessel
    offset: [15 m, 5 m, 20 m]
    rotation: [10 deg, 20 deg, 30 deg]
    mass: 6 t
    cog: [0.3 m, -0.2 m, 0.1 m]
    shape: {box: [4 m, 2 m, 1 m]}
    vertices: {eye: [0 m, 0 m, 0.5 m]}
rigging:
  sling:
    type: sling
    from: {body: vessel, vertex: top}
    to: {body: load, vertex: eye}
    length: 30 m
    ea: 5e8 N
    damping: 0 %
plan:
  - name: hang
