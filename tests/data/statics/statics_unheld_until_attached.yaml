# A crate whose only sling is attached in the second step: in the first step nothing holds it,
# and statics must say so instead of printing a number (statics_test).
liftplan: 1
name: crate slung late
vessel: {}
cranes:
  crane:
    base: [0 m, 0 m, 0 m]
    bodies:
      post:
        mass: 20 t
        shape: {box: [1 m, 1 m, 20 m], center: [0 m, 0 m, 10 m]}
        vertices: {top: [0 m, 0 m, 20 m]}
loads:
  crate:
    parent: vessel
    offset: [0 m, 0 m, 12 m]
    mass: 10 t
    shape: {box: [2 m, 2 m, 2 m]}
    vertices: {lug: [0 m, 0 m, 1 m]}
rigging:
  sling:
    type: sling
    from: {body: crane.post, vertex: top}
    to: {body: crate, vertex: lug}
    length: 7 m
    ea: 1e8 N
plan:
  - name: before-slinging
  - name: slung
    attach: [sling]
