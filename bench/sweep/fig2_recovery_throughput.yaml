# Throughput of the sweep's hot loop: paper 1 Fig. 2 recovery (robots/scenarios/pd1991_fig2_recovery.yaml,
# 10 s, recovery law 20) at dopri5 1e-10, 400 cases (set points of q1 from 5 to 25 deg x 40 initial
# q2 from 20 to 40 deg) - every case a full 10 s run (bench/sweep/throughput.sh).
sweep: fig2_recovery_throughput
scenario:
  robot: ../../robots/pd1991_fixed_2link.yaml
  failed_joints: [q1]
  controller:
    law: recovery
    sacrificed: q2
    kp: 4
    kd: 4
    set_points: {q1_deg: 20}
  initial: {q1_deg: 0, q2_deg: 30}
  duration: 10
  output_period: 0.01
  integrator: {method: dopri5, abs_tol: 1e-10, rel_tol: 1e-10}
vary:
  controller:
    set_points.q1_deg: {from: 5, to: 25, count: 10}
  initial:
    q2_deg: {from: 20, to: 40, count: 40}
