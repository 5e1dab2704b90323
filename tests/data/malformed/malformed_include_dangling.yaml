# Malformed: a dangling parent inside the included crane definition
liftplan: 1
name: base scene for the malformed corpus
vessel:
  heel: 2 deg
  hull: {length: 90 m, beam: 20 m, depth: 8 m}
cranes:
  include: include_crane_dangling.yaml
loads:
  payload:
    parent: crane.hook
    at: eye
    joint: pinned
    mass: 100 t
    shape: {box: [6 m, 6 m, 5 m]}
plan:
  - name: lift
    set: {crane.slew: 10 deg, crane.hoist: 15 m}
