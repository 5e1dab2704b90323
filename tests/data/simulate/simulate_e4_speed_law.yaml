# The E4 crane of scenes/e4_simple_crane.yaml (160 t payload pinned in a 5 t hook, one hoist part,
# EA 5e8 N) with a hoist winch whose speed falls with its load, 0.5 m/s empty to 0.1 m/s at 2 MN,
# and an undamped hoist rope: lowered 2 m below the jib tip (18 m -> 20 m), then hoisted back.
# simulate_checks_test.cpp runs it with the plan's speed (read at the static load) and with the
# speed read at each instant's load.
include: ../../../scenes/e4_simple_crane.yaml
cranes:
  crane:
    actuators:
      hoist_winch: {type: winch, body: house, vertex: drum,
                    speed: {load: [0 kN, 2000 kN], speed: [0.5 m/s, 0.1 m/s]}}
    ropes:
      hoist: {damping: 0 %}
plan:
  - name: lift
    set:
      crane.luff: 45 deg
      crane.hook_below_tip: 18 m
      crane.slew: 0 deg
  - name: lower
    set:
      crane.hook_below_tip: 20 m
  - name: raise
    set:
      crane.hook_below_tip: 18 m
