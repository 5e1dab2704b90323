# SceneWorld fixture: a 6 t load on a 20 m sling (EA 5e8 N, no material damping) from a vessel
# point that heaves 1 m sin(2 pi t / 1.5 s) (engine_heave_1p5s.csv).
liftplan: 1
name: engine heave fixture, 1.5 s
vessel:
  vertices: {top: [0 m, 0 m, 30 m]}
  motion: {file: engine_heave_1p5s.csv}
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
