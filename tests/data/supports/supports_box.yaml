# SceneWorld fixture: a 40 t box standing on the deck (z = 0) on four support vertices at the
# corners of a 6 m x 3 m rectangle, COG off-centre (1 m towards the bow, 0.5 m to port). A fifth
# support vertex, in the middle, is 5 cm above the box's bottom: it never touches the deck.
# Equal springs under a rigid body share the weight W linearly (the lever rule in x and in y):
#   N_i = W (1/4 + x_i cx / (4 a^2) + y_i cy / (4 b^2)),  a = 3 m, b = 1.5 m.
# A tugger on the box's bow end pulls it forward horizontally (tension set by the test).
liftplan: 1
name: supports box fixture
vessel:
  vertices:
    fairlead: [30 m, 0 m, 1 m]
loads:
  box:
    parent: vessel
    offset: [0 m, 0 m, 0 m]
    mass: 40 t
    cog: [1 m, 0.5 m, 1 m]
    shape: {box: [8 m, 4 m, 2 m], center: [0 m, 0 m, 1 m]}
    vertices:
      aft_sb: [-3 m, -1.5 m, 0 m]
      fwd_sb: [3 m, -1.5 m, 0 m]
      fwd_ps: [3 m, 1.5 m, 0 m]
      aft_ps: [-3 m, 1.5 m, 0 m]
      middle: [0 m, 0 m, 0.05 m]
      bow: [4 m, 0 m, 1 m]
    supports:
      points: [aft_sb, fwd_sb, fwd_ps, aft_ps, middle]
      height: 0 m
      stiffness: 1e9 N/m
tuggers:
  pull:
    from: {body: vessel, vertex: fairlead}
    to: {body: box, vertex: bow}
    tension: 1 kN
    ea: 5e7 N
plan:
  - name: rest
