# penafernandez_dcsv: LPV-MPC on the DCSV polytope with the Polya relaxation (eqs. (7), (13)-(21)),
# added to the auxiliary law (2) inside the inner loop (1). Defaults: the "aux16" setting N = N_p = 2.
# Every value the text leaves open is chosen here and listed in papers/penafernandez_dcsv/NOTES.md.
defaults:
  - /schema/controller/lpv_mpc@_here_
  - _self_
_target_: repro.controllers.lpv_mpc.LPVMPC
K_p: 10.0            # [1/s^2] (printed)
K_i: 0.0             # [1/s^3] (printed)
K_d: 18.0            # [1/s] (printed)
damping: 0.05        # [-] damped least-squares inverse of J_b (as aux02)
q_start: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]                                   # [rad] (printed)
q_end: [0.0, 0.0, -1.5707963267948966, 1.5707963267948966, 0.0, 0.0]     # [rad] (reading of the print)
horizon: 2           # N (aux16)
polya_degree: 2      # N_p (aux16)
sample_time: 0.01    # [s] prediction sample = integrator dt (chosen)
discretization: zoh  # vertex models: exact zero-order hold per vertex
q_xi: [100.0, 100.0, 100.0]     # Q on the translational SE(3) error [1/m] (chosen)
q_zeta: [10.0, 10.0, 10.0]      # Q on the linear twist error [s/m] (chosen)
q_sigma: [0.1, 0.1]  # Q on the joint-1 spring torques [1/(N m)] (chosen)
r: 0.1               # R on v (chosen)
terminal: 10.0       # P = terminal * Q (chosen)
v_max: 1.0           # [m/s^2, rad/s^2] input polytope U: |v|_inf <= v_max (chosen)
dcsv_radii: [5.0, 5.0]   # [N m] DCSV polytope Omega: |K delta|/r1 + |C delta'|/r2 <= 1 (chosen)
dcsv_weight: 100.0   # penalty of Omega's slack (chosen)
rho_margin: 0.25     # widening of the scheduling bounds along the task (chosen)
cross_check: true   # solve each step's LP also with HiGHS (dual simplex, own warm start) and log the difference
solver: clarabel     # clarabel (Clarabel's own API on the compiled LP data) | highs (dual simplex, warm
                     # start from the previous basis) | cvxpy (problem.solve with Clarabel, for cross-checking)
