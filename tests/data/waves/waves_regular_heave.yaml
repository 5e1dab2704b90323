# Scene-level waves fixture: the 6 t load of engine_heave.yaml on its 20 m sling (EA 5e8 N, no
# damping), the vessel heaving on a unit heave RAO (waves_unit_heave.csv) in a regular wave of
# 2 m height (amplitude 1 m) and 10 s period, ramped in over one period.
liftplan: 1
name: regular wave, unit heave RAO
vessel:
  vertices: {top: [0 m, 0 m, 30 m]}
environment:
  waves: {type: regular, height: 2 m, period: 10 s, heading: 180 deg}
  duration: 40 s
  rao: {file: waves_unit_heave.csv}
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
    wait: 30 s
