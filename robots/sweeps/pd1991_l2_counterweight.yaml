# Papadopoulos & Dubowsky (1991), Fig. 3 (Table I) with joint 2 failed under the PD law (23), as in
# Figs. 4-7: how does the drift depend on the counterweight that moves link 2's CM towards joint 2?
# l2 runs from 0 (Figs. 6-7: CM on joint 2's axis, q2 ignorable) to 0.5 m (Table I, Figs. 4-5), and
# each design is started from the same 200 random configurations at rest. The paper's claim: only
# l2 = 0 makes q2 ignorable (eqs. 14-16, A2-A4), so only there does q2 reach its set point with q1
# coming to rest; for any l2 > 0 q1 keeps drifting. The exact verdict column says the same per case
# (recoverable_stable only at l2 = 0), the drift_free column measures it.
sweep: pd1991_l2_counterweight
description: Paper 1 Fig. 3 arm, joint 2 failed, PD law (23) - drift-free recovery vs l2
scenario: ../scenarios/pd1991_fig4_drift.yaml
vary:
  parameters:
    l2: {from: 0, to: 0.5, count: 11}      # m
  initial:
    q1_deg: {random: [-180, 180]}
    q2_deg: {random: [-150, 150]}
draws: 200
seed: 1991
tolerance_deg: 1          # reached: |q2 - 0| <= 1 deg at t = 20 s
rate_tolerance: 1e-3      # drift_free: reached and |q1_dot(20 s)| <= 1e-3 rad/s
