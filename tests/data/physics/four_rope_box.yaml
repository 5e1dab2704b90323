# Physics fixture: a 100 t box (10 x 4 x 2 m, solid) on four vertical 10 m slings of EA 1e8,
# 2e8, 3e8 and 4e8 N from four vessel points 10 m above its corners' level: statically
# indeterminate. Heavily damped slings (90 % of critical; a scene may give less than 100 %) so
# that it settles.
liftplan: 1
name: physics fixture, four-rope box
vessel:
  vertices:
    h0: [5 m, 2 m, 10 m]
    h1: [-5 m, 2 m, 10 m]
    h2: [-5 m, -2 m, 10 m]
    h3: [5 m, -2 m, 10 m]
loads:
  box:
    parent: vessel
    offset: [0 m, 0 m, 0 m]
    mass: 100 t
    shape: {box: [10 m, 4 m, 2 m]}
    vertices:
      c0: [5 m, 2 m, 0 m]
      c1: [-5 m, 2 m, 0 m]
      c2: [-5 m, -2 m, 0 m]
      c3: [5 m, -2 m, 0 m]
rigging:
  s0: {type: sling, from: {body: vessel, vertex: h0}, to: {body: box, vertex: c0}, length: 10 m, ea: 1e8 N, damping: 90 %}
  s1: {type: sling, from: {body: vessel, vertex: h1}, to: {body: box, vertex: c1}, length: 10 m, ea: 2e8 N, damping: 90 %}
  s2: {type: sling, from: {body: vessel, vertex: h2}, to: {body: box, vertex: c2}, length: 10 m, ea: 3e8 N, damping: 90 %}
  s3: {type: sling, from: {body: vessel, vertex: h3}, to: {body: box, vertex: c3}, length: 10 m, ea: 4e8 N, damping: 90 %}
plan:
  - name: hang
