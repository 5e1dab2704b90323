# Four hooks, two spreader bars, four elastic slings under one 200 t module whose COG is 1 m
# towards spreader b (statics_test: load sharing against an independent energy minimisation).
# Each hook is a point mass at its spreader lug: rope and pin both at the hook origin.
liftplan: 1
name: four-hook lift with two spreader bars
vessel: {deck_height: 0 m}
cranes:
  gantry:
    base: [0 m, 0 m, 0 m]
    bodies:
      frame:
        mass: 300 t
        cog: [0 m, 0 m, 15 m]
        shape: {box: [16 m, 12 m, 30 m], center: [0 m, 0 m, 15 m]}
        vertices:
          top_1: [-6 m, 4 m, 30 m]
          top_2: [-6 m, -4 m, 30 m]
          top_3: [6 m, 4 m, 30 m]
          top_4: [6 m, -4 m, 30 m]
    hooks:
      hook_1: &hook
        parent: vessel
        offset: [-6 m, 4 m, 20 m]
        mass: 5 t
        shape: {sphere: 0.4 m}
        vertices: {eye: [0 m, 0 m, 0 m]}
      hook_2: {<<: *hook, offset: [-6 m, -4 m, 20 m]}
      hook_3: {<<: *hook, offset: [6 m, 4 m, 20 m]}
      hook_4: {<<: *hook, offset: [6 m, -4 m, 20 m]}
    ropes:
      rope_1: &rope
        path: [{thimble: top_1, on: frame}, {thimble: eye, on: hook_1}]
        length: 10 m
        ea: 2e8 N
      rope_2: {<<: *rope, path: [{thimble: top_2, on: frame}, {thimble: eye, on: hook_2}]}
      rope_3: {<<: *rope, path: [{thimble: top_3, on: frame}, {thimble: eye, on: hook_3}]}
      rope_4: {<<: *rope, path: [{thimble: top_4, on: frame}, {thimble: eye, on: hook_4}]}
rigging:
  spreader_a: &bar
    type: spreader_bar
    parent: gantry.hook_1
    at: eye
    vertex: lug_1
    mass: 20 t
    shape: {box: [1 m, 11 m, 1 m]}
    vertices:
      lug_1: [0 m, 4 m, 0 m]
      lug_2: [0 m, -4 m, 0 m]
      end_1: [0 m, 5 m, -0.5 m]
      end_2: [0 m, -5 m, -0.5 m]
    couplings:
      second_hook: {to: gantry.hook_2, at: eye, vertex: lug_2}
  spreader_b:
    <<: *bar
    parent: gantry.hook_3
    couplings:
      second_hook: {to: gantry.hook_4, at: eye, vertex: lug_2}
  sling_a1: &sling
    type: sling
    from: {body: spreader_a, vertex: end_1}
    to: {body: module, vertex: pad_a1}
    length: 8 m
    ea: 1e8 N
  sling_a2: {<<: *sling, from: {body: spreader_a, vertex: end_2}, to: {body: module, vertex: pad_a2}}
  sling_b1: {<<: *sling, from: {body: spreader_b, vertex: end_1}, to: {body: module, vertex: pad_b1}}
  sling_b2: {<<: *sling, from: {body: spreader_b, vertex: end_2}, to: {body: module, vertex: pad_b2}}
loads:
  module:
    parent: vessel
    offset: [0 m, 0 m, 11.5 m]
    mass: 200 t
    cog: [1 m, 0 m, -2 m]
    shape: {box: [12 m, 10 m, 4 m], center: [0 m, 0 m, -2 m]}
    vertices:
      pad_a1: [-6 m, 5 m, 0 m]
      pad_a2: [-6 m, -5 m, 0 m]
      pad_b1: [6 m, 5 m, 0 m]
      pad_b2: [6 m, -5 m, 0 m]
plan:
  - name: hang
