# SceneWorld fixture: a 10 t hook on a four-part tackle under one upper block; the winch on the
# beam. Frictionless sheaves: the line tension is W / 4 and paying out d lowers the hook by d / 4
# (plus the stretch). The hook starts right below the block's departure point.
liftplan: 1
name: engine reeving fixture
vessel: {}
cranes:
  gantry:
    base: [0 m, 0 m, 0 m]
    bodies:
      beam:
        mass: 20 t
        shape: {box: [12 m, 1 m, 1 m]}
        offset: [0 m, 0 m, 20 m]
        vertices: {drum: [-6 m, 0 m, 0.5 m]}
        sheaves:
          block: {position: [0 m, 0 m, 0 m], axis: [0, 1, 0], diameter: 1 m}
    hooks:
      hook:
        parent: vessel
        offset: [0.5 m, 0 m, 10 m]
        mass: 10 t
        shape: {box: [1 m, 1 m, 1 m]}
        vertices: {top: [0 m, 0 m, 0 m]}
    actuators:
      winch: {type: winch, body: beam, vertex: drum, speed: 0.5 m/s}
    ropes:
      tackle:
        path: [{winch: winch}, {sheave: block, on: beam}, {thimble: top, on: hook}]
        parts: 4
        ea: 1e8 N
        damping: 50 %
plan:
  - name: hang
