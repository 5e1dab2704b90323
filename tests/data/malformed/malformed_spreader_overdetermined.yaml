# Malformed: a spreader bar fixed in all six DOF to two hooks
liftplan: 1
name: base scene for the malformed corpus
vessel:
  heel: 2 deg
  hull: {length: 90 m, beam: 20 m, depth: 8 m}
cranes:
  crane:
    base: [0 m, 0 m, 0 m]
    bodies:
      column:
        mass: 50 t
        shape: {box: [2 m, 2 m, 10 m]}
        vertices: {top: [0 m, 0 m, 10 m]}
      jib:
        parent: column
        at: top
        joint: {rz: slew_gear}
        mass: 75 t
        shape: {box: [20 m, 1.5 m, 1.5 m], center: [10 m, 0 m, 0 m]}
        vertices: {drum: [1 m, 0 m, 0 m]}
        sheaves:
          tip: {position: [20 m, 0 m, 0 m], axis: [0, 1, 0], diameter: 0.5 m}
    hooks:
      hook:
        parent: jib
        offset: [20 m, 0 m, -20 m]
        mass: 5 t
        shape: {box: [1 m, 1 m, 1.5 m]}
        vertices: {top: [0 m, 0 m, 0 m], eye: [0 m, 0 m, -1 m]}
      aux_hook:
        parent: jib
        offset: [15 m, 0 m, -20 m]
        joint: pinned
        mass: 2 t
        shape: {box: [1 m, 1 m, 1 m]}
        vertices: {eye: [0 m, 0 m, -0.5 m]}
    actuators:
      slew_gear: {type: slewing_gear, speed: 0.5 deg/s}
      hoist_winch: {type: winch, body: jib, vertex: drum, speed: 0.3 m/s}
    ropes:
      hoist:
        path:
          - {winch: hoist_winch}
          - {sheave: tip, on: jib}
          - {thimble: top, on: hook}
        ea: 5e8 N
    controllers:
      slew: {type: slew_angle, actuator: slew_gear}
      hoist: {type: hook_height, hook: hook, actuator: hoist_winch}
rigging:
  bar:
    type: spreader_bar
    parent: crane.hook
    at: eye
    joint: fixed
    couplings:
      aux_end: {to: crane.aux_hook, at: eye, joint: fixed}
    mass: 10 t
    shape: {box: [8 m, 0.5 m, 0.5 m]}
loads:
  payload:
    parent: bar
    joint: pinned
    mass: 100 t
    shape: {box: [6 m, 6 m, 5 m]}
plan:
  - name: lift
    set: {crane.slew: 10 deg, crane.hoist: 15 m}
