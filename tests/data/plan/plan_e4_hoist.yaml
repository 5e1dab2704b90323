# The E4 crane (included as shipped) with a second step that hoists the hook by 2 m: 2 m of
# payout at the winch's 0.3 m/s (planner_test: step duration).
include: ../../../scenes/e4_simple_crane.yaml
plan:
  - name: lift
    set: {crane.luff: 45 deg, crane.hook_below_tip: 20 m, crane.slew: 0 deg}
  - name: hoist
    set: {crane.hook_below_tip: 18 m}
