# Three independent mistakes: all are reported at once, in file order (document_test).
liftplan: 1
vessel:
  heel: 3 kg
cranes:
  crane:
    base: [0 m, 0 m]
    bodies:
      column:
        mass: -50 t
        shape: {box: [2 m, 2 m, 10 m]}
