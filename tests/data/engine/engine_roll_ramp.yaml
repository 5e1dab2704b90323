# SceneWorld fixture: a 6 t load on a 20 m sling (EA 5e8 N, no material damping) from a vessel
# point 30 m above the roll axis; the vessel rolls smoothly to 5 deg in 60 s and holds it
# (engine_roll_ramp.csv).
liftplan: 1
name: engine roll fixture, quasi-static roll to 5 deg
vessel:
  vertices: {top: [0 m, 0 m, 30 m]}
  motion: {file: engine_roll_ramp.csv}
loads:
  load:
    parent: vessel
    offset: [0 m, 0 m, 10 m]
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
