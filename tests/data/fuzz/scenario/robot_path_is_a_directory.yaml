# Papadopoulos  D&ubfailed, recovers drifting (eq. 16).
scenario: pd1991_fig4_drift
description: Paper 1 Fig. 4 - free-floating arm, joint 2 failed, PD law (23); q1 drifts
robot: ../.    # joint j put_period: 5.01
integrator:
  method: dopri2
  abs_tol: 1e-11
  rel_tol: 1e-11
