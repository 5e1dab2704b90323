# SceneWorld fixture: a 10 t box fixed to the vessel at a bracket 2 m aft of its COG, and a 4 t
# ball pinned to the vessel 5 m above its COG (hanging at rest): the couplings carry the weights
# and, for the fixed box, the weight's moment about the bracket.
liftplan: 1
name: engine fixed bracket fixture
vessel:
  vertices:
    bracket: [0 m, 0 m, 10 m]
    pin: [10 m, 0 m, 20 m]
loads:
  box:
    parent: vessel
    at: bracket
    vertex: lug
    joint: fixed
    mass: 10 t
    shape: {box: [4 m, 2 m, 2 m]}
    vertices: {lug: [-2 m, 0 m, 0 m]}
  ball:
    parent: vessel
    at: pin
    vertex: eye
    joint: pinned
    mass: 4 t
    shape: {sphere: 0.5 m}
    vertices: {eye: [0 m, 0 m, 5 m]}
plan:
  - name: hold
