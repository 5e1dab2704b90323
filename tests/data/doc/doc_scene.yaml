liftplan: 1
name: include test
vessel:
  heel: 1 deg
cranes:
  aft:
    include: doc_crane.yaml
    base: [-20 m, 0 m, 3 m]
  fwd:
    include: [doc_crane.yaml, doc_crane_heavy.yaml]
    base: [20 m, 0 m, 3 m]
    hooks:
      hook:
        mass: 7 t
plan:
  - name: start
    set: {aft.payout: 12 m}
