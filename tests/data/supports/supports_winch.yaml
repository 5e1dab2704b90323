# SceneWorld fixture: the 40 t box of supports_box.yaml (without its middle vertex) hangs from a
# gantry beam on one part of wire, 0.3 m above the deck it is to be set down on. The wire runs
# from the winch on the beam over a sheave straight down to a thimble on the box's top, above
# its COG.
liftplan: 1
name: supports winch fixture
vessel: {}
cranes:
  gantry:
    base: [0 m, 0 m, 0 m]
    bodies:
      beam:
        mass: 20 t
        shape: {box: [12 m, 1 m, 1 m]}
        offset: [1 m, 0.5 m, 20 m]
        vertices: {drum: [-6 m, 0 m, 0.5 m]}
        sheaves:
          block: {position: [0 m, 0 m, 0 m], axis: [0, 1, 0], diameter: 1 m}
    actuators:
      winch: {type: winch, body: beam, vertex: drum, speed: 0.02 m/s}
    ropes:
      hoist:
        path: [{winch: winch}, {sheave: block, on: beam}, {thimble: top, on: box}]
        ea: 1e8 N
loads:
  box:
    parent: vessel
    offset: [0.5 m, 0 m, 0.3 m]
    mass: 40 t
    cog: [1 m, 0.5 m, 1 m]
    shape: {box: [8 m, 4 m, 2 m], center: [0 m, 0 m, 1 m]}
    vertices:
      top: [1 m, 0.5 m, 2 m]
      aft_sb: [-3 m, -1.5 m, 0 m]
      fwd_sb: [3 m, -1.5 m, 0 m]
      fwd_ps: [3 m, 1.5 m, 0 m]
      aft_ps: [-3 m, 1.5 m, 0 m]
    supports:
      points: [aft_sb, fwd_sb, fwd_ps, aft_ps]
      height: 0 m
      stiffness: 1e9 N/m
plan:
  - name: rest
