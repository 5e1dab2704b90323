# A 20 t hook block on two hoist ropes from two synchronised winch drums, each rope over its own
# sheave of a fixed gantry beam and reeved in 2 parts, both falls vertical (the sheaves' inner
# tangents 1 m apart, right over the block's two thimbles). The block's COG is 0.25 m towards
# rope b, so statics must share the weight 1:3 (each rope's line tension W/8 and 3W/8).
# The initial payouts differ (rope a is given a length, b from the geometry) to show that the
# drums keep their offsets.
liftplan: 1
name: Hook on two synchronised winches

vessel:
  deck_height: 0 m
  vertices:
    drum_a: [-5 m, 0 m, 20.5 m]
    drum_b: [5 m, 0 m, 20.5 m]

cranes:
  gantry:
    base: [0 m, 0 m, 0 m]
    bodies:
      beam:
        mass: 10 t
        shape: {box: [4 m, 1 m, 1 m], center: [0 m, 0 m, 21 m]}
        sheaves:
          a: {position: [-1 m, 0 m, 20 m], axis: [0, 1, 0], diameter: 1 m}
          b: {position: [1 m, 0 m, 20 m], axis: [0, -1, 0], diameter: 1 m}
    hooks:
      block:
        parent: vessel
        offset: [0 m, 0 m, 10 m]
        mass: 20 t
        cog: [0.25 m, 0 m, -1 m]
        shape: {box: [1.5 m, 1 m, 2 m], center: [0 m, 0 m, -1 m]}
        vertices:
          thimble_a: [-0.5 m, 0 m, 0 m]
          thimble_b: [0.5 m, 0 m, 0 m]
    actuators:
      winch_a: {type: winch, body: vessel, vertex: drum_a, speed: 0.2 m/s}
      winch_b: {type: winch, body: vessel, vertex: drum_b, speed: 0.2 m/s}
    ropes:
      rope_a:
        path: [{winch: winch_a}, {sheave: a, on: beam}, {thimble: thimble_a, on: block}]
        parts: 2
        ea: 1e9 N
        length: 24.015 m
      rope_b:
        path: [{winch: winch_b}, {sheave: b, on: beam}, {thimble: thimble_b, on: block}]
        parts: 2
        ea: 1e9 N
    controllers:
      height: {type: hook_height, hook: block, actuators: [winch_a, winch_b]}

plan:
  - name: low
    set: {gantry.height: 10 m}
  - name: high
    set: {gantry.height: 12 m}
