# Physics fixture: a 6 t point mass on a 20 m sling (EA 5e8 N, no material damping) from a fixed
# vessel point 30 m up. The sling is fastened at the load's COG, so the load's small inertia
# never enters: a point mass on an elastic, tension-only rope. The tests set the sling's length,
# damping and the load's mass and start state.
liftplan: 1
name: physics fixture, hanging load
vessel:
  vertices: {top: [0 m, 0 m, 30 m]}
loads:
  load:
    parent: vessel
    offset: [0 m, 0 m, 10 m]
    mass: 6 t
    inertia: [1 kg*m^2, 1 kg*m^2, 1 kg*m^2]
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
