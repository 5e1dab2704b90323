# SceneWorld fixture: a 6 t load on a 20 m sling (EA 5e8 N, no material damping) from a vessel
# point 10 m from the yaw axis; the vessel's yaw rate ramps smoothly to 0.5 rad/s in 30 s and
# then holds it to 160 s (engine_roll_yaw_rate.csv).
liftplan: 1
name: engine roll fixture, constant yaw rate
vessel:
  vertices: {top: [10 m, 0 m, 30 m]}
  motion: {file: engine_roll_yaw_rate.csv}
loads:
  load:
    parent: vessel
    offset: [10 m, 0 m, 10 m]
    mass: 6 t
    shape: {sphere: 0.5 m}
    vertices: {eye: [0 m, 0 m, 0 m]}
rigging:
  sling:
    type: sling
    from: {body: vessel, vertex: top}
    to: {body: load, vertex: eye}
    length: 20 m
    ea: 5e8 N
    damping: 0 %
plan:
  - name: hang
