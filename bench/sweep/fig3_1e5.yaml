# 10^5 cases of paper 1 Fig. 3 (robots/scenarios/pd1991_fig4_drift.yaml: joint 2 failed, PD law 23,
# 20 s, dopri5 1e-10): 10 designs l2 = 0.05 .. 0.5 m x 10^4 random initial states (bench/sweep/throughput.sh).
sweep: fig3_1e5
scenario: ../../robots/scenarios/pd1991_fig4_drift.yaml
vary:
  parameters:
    l2: {from: 0.05, to: 0.5, count: 10}
  initial:
    q1_deg: {random: [-180, 180]}
    q2_deg: {random: [-150, 150]}
draws: 10000
seed: 5
