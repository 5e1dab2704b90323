# A crane defined once, included by doc_scene.yaml (document_test).
base: [0 m, 0 m, 0 m]
bodies:
  column:
    mass: 50 t
    shape: {box: [2 m, 2 m, 10 m], center: [0 m, 0 m, 5 m]}
    cog: [0 m, 0 m, 5 m]
    vertices: {top: [0 m, 0 m, 10 m], drum: [-1 m, 0 m, 2 m]}
    sheaves:
      tip: {position: [0 m, 0 m, 10 m], axis: [0, 1, 0], diameter: 0.5 m}
hooks:
  hook:
    parent: column
    at: top
    offset: [0 m, 0 m, -5 m]
    mass: 5 t
    shape: {sphere: 0.5 m}
    vertices: {top: [0 m, 0 m, 0 m]}
actuators:
  winch: {type: winch, body: column, vertex: drum, speed: 0.2 m/s}
ropes:
  hoist:
    path: [{winch: winch}, {sheave: tip, on: column}, {thimble: top, on: hook}]
    ea: 1e8 N
controllers:
  payout: {type: actuator, actuator: winch}
