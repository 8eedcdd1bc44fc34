# Checkable statements of Pena Fernandez (JRC), sec. V. Metrics: repro.papers.penafernandez_dcsv.metrics and
# repro.metrics.common; tolerances are stated, never widened to pass. Causes of failures: NOTES.md.
# kind: reproduction (default) or check (true by construction of our inputs, a threshold we chose, or a
# numerics check). controls: plausible wrong readings under which the claim should fail (NOTES.md,
# "Controls, kinds and assumptions"); the rigid arm is CASE 1's (K, C) with its integrator.
- id: aux16_tracks_better_than_aux02_case2
  figure: fig5
  experiments: [aux16_case2, aux02_case2]
  statement: "by using aux16 with N = 2 and N_p = 2, the path tracking is better than aux02"
  metric: scalar_ratio
  args: {numerator: aux16_case2, denominator: aux02_case2, name: error_rms}
  paper: "< 1"
  unit: "-"
  tolerance: {range: [0.0, 1.0]}
  source: sec. V, fig. 5
  note: >-
    RMS of the world-frame position error over 0-2 s, aux16 over aux02, CASE 2. The paper prints no size
    ('better'; fig. 5's 3-D axes cannot resolve millimetres), so the range stays [0, 1]. WEAK: it passes
    for the rigid arm too (the gain is the MPC's extra error feedback on the slow printed PD, not a
    compensation of the flexibility) and for a faster PD. Depends on dcsv_radius: with a binding DCSV
    polytope (V* radius 0.3 N m) aux16 tracks worse than aux02 (1.40; evaluated on the MPC run alone,
    aux02 has no such key)
  controls:
    - id: rigid_arm
      overrides: [model.K=1.0e11, model.C=1.0e4, integrator=radau_hold]
      why: "a rigid joint 1: if the gain were the flexibility compensation the paper credits, it would vanish"
    - id: critically_damped_pd
      overrides: [controller.K_p=81.0]
      why: "a PD someone might tune (K_p = K_d^2/4 = 81 with the printed K_d = 18): little left for the MPC to add"
- id: aux16_does_not_reach_end_case2
  figure: fig5
  experiments: [aux16_case2]
  kind: check
  statement: "the end-effector does not reach the end point (aux16, CASE 2)"
  metric: scalar_scaled
  args: {experiment: aux16_case2, name: error_end, scale: 1000.0}
  paper: "> 1"
  unit: mm
  tolerance: {range: [1.0, null]}
  source: sec. V, fig. 5
  note: >-
    check, not evidence: distance from the printed end point at t = 2 s against a threshold we chose
    (1 mm); every MPC run misses by more (aux16N CASE 2 1.68 mm, aux16 CASE 1 1.73 mm; first pass's
    rho_frozen form 1.46, 2.05 mm), so it cannot tell aux16 from aux16N (with lambda = 0.01 and the
    rho_frozen form it missed by 0.96 mm). The paper's cause of the miss is tested by aux16_end_miss_from_torsion
- id: aux16_end_miss_from_torsion
  figure: fig5
  experiments: [aux16_case2, aux16_case1]
  statement: "the end-effector does not reach the end point because the compensation for the additional torsional effect imposed on the first joint is insufficient"
  metric: scalar_ratio
  args: {numerator: aux16_case2, denominator: aux16_case1, name: error_end}
  paper: "> 1"
  unit: "-"
  tolerance: {range: [1.0, null]}
  source: sec. V, fig. 5
  note: >-
    end-point miss of aux16 with the torsion (CASE 2) over that without it (CASE 1, practically rigid):
    the paper's cause implies a larger miss in CASE 2. Passes with the task simplex (1.08: 1.87 against
    1.73 mm), WEAK: its only control (N_p = 0) passes too (1.078), and it depends on the polytope: the
    first pass's rho_frozen form gives 0.74 (fail; CASE 1 2.05 against 1.51 mm). With rho_frozen it
    passed under five declared alternatives (J_m = 0.01: 1.12; binding DCSV polytope: 6.8; T_s = 20 ms:
    1.16; R = 1: 1.01; lambda = 0.2: 1.02): the ordering of two mm-scale misses follows modelling
    choices; no control that removes the torsion from one run only is available (a rigid arm in both
    gives exactly 1, inside the range). NOTES.md
  controls:
    - id: polya_off
      overrides: [controller.polya_degree=0]
      why: "the Polya relaxation off (plain coefficient test, N_p = 0)"
- id: aux16N_tracks_better_than_aux16_case2
  figure: fig5
  experiments: [aux16N_case2, aux16_case2]
  statement: "after setting N = 3 and N_p = 5 ... the tracking was improved"
  metric: scalar_ratio
  args: {numerator: aux16N_case2, denominator: aux16_case2, name: error_rms}
  paper: "< 1"
  unit: "-"
  tolerance: {range: [0.0, 0.999]}
  source: sec. V, fig. 5
  note: >-
    RMS error of aux16N over aux16, CASE 2. 'improved' read as at least 0.1 % lower (was < 1, which counts
    as improved a ratio of 1 - 4e-7, what two runs that differ only in the Polya degree give; 0.1 % is
    chosen, not printed, and was not set against the value). 0.939 with the task simplex (rho_frozen:
    0.974). The gain comes from N: with N = 2 in both runs (only N_p raised) the ratio is 1.0000
    (control same_horizon, fails); N_p = 0 in both gives 0.937 and no polytope at all (theta at its
    predicted point, control nominal_polytope) 0.943: neither the Polya degree nor the polytope makes the
    improvement. With rho_frozen it depended on dcsv_radius (binding polytope: 1.16) and dls_damping
    (lambda = 0.01: 1.013)
  controls:
    - id: same_horizon
      overrides: [controller.horizon=2]
      why: "only the Polya degree raised (N = 2 in both): the paper credits N_p along with N"
    - id: polya_off
      overrides: [controller.polya_degree=0]
      why: "the Polya relaxation off in both (N_p = 0): only the horizon differs"
    - id: nominal_polytope
      overrides: [controller.polytope=task_nominal]
      why: "no polytope (theta at its predicted point, nothing uncertain): if the gain were the robust LPV part's, it would vanish"
- id: aux16N_tracks_better_than_aux16_case1
  figure: fig5
  experiments: [aux16N_case1, aux16_case1]
  statement: "after setting N = 3 and N_p = 5 ... the tracking was improved (CASE 1)"
  metric: scalar_ratio
  args: {numerator: aux16N_case1, denominator: aux16_case1, name: error_rms}
  paper: "< 1"
  unit: "-"
  tolerance: {range: [0.0, 0.999]}
  source: sec. V, fig. 5
  note: >-
    as the CASE 2 claim ('improved' read as at least 0.1 % lower RMS; was < 1). 0.838 with the task
    simplex (rho_frozen: 0.740). WEAK now: raising N_p alone at N = 2 (control same_horizon) also improves,
    by 0.3 % (0.9971; rho_frozen: 1 - 4e-8), and no polytope (nominal_polytope) gives 0.898
  controls:
    - id: same_horizon
      overrides: [controller.horizon=2]
      why: "only the Polya degree raised (N = 2 in both): the paper credits N_p along with N"
    - id: nominal_polytope
      overrides: [controller.polytope=task_nominal]
      why: "no polytope (theta at its predicted point, nothing uncertain): if the gain were the robust LPV part's, it would vanish"
- id: violation_drops_aux16_to_aux16N_case2
  figure: fig6
  experiments: [aux16_case2, aux16N_case2]
  statement: "the scale in Fig. 6b (1e-10) is lower than in Fig. 6a (1e-6)"
  metric: scalar_ratio
  args: {numerator: aux16_case2, denominator: aux16N_case2, name: violation_max}
  paper: 1.0e4
  unit: "-"
  tolerance: {range: [100.0, null]}
  source: sec. V, fig. 6
  note: >-
    max |q1' - theta1'|/sqrt(2) (the physical rate mismatch of joint 1) of aux16 over aux16N, CASE 2
    ('orders of magnitude' read as >= 1e2). Fails (1.40; rho_frozen 1.00): the mismatch is set by the spring and the torque
    joint 1 must transmit, which the MPC barely changes; no declared alternative rescues it (NOTES.md).
    The printed formula read literally gives rounding only (violation_printed_formula_drop_case1)
  controls:
    - id: rigid_arm
      overrides: [model.K=1.0e11, model.C=1.0e4, integrator=radau_hold]
      why: "a rigid joint 1: nothing left for the MPC to reduce"
- id: violation_scale_aux16_case1
  figure: fig6
  experiments: [aux16_case1]
  statement: "aux16: ||A^T(q) q'||_inf of order 1e-6 (fig. 6a)"
  metric: scalar_scaled
  args: {experiment: aux16_case1, name: violation_max}
  paper: 1.0e-6
  unit: rad/s
  tolerance: {range: [1.0e-7, 1.0e-5]}
  source: fig. 6a
  note: >-
    physical rate mismatch |q1' - theta1'|/sqrt(2); fig. 6a's axis (0 to ~6e-6) read as order 1e-6.
    Fails: with K = 1e11 N m/rad it is ~1.6e-12 rad/s for every controller (the deflection is tau/K); no
    declared alternative rescues it. The printed formula evaluated literally gives rounding of a quantity
    zero by construction here (violation_printed_formula_scale_aux16_case1)
  controls:
    - id: case2_spring
      overrides: [model.K=9.025, model.C=6.650, integrator=rk4]
      why: "the other case's spring (the two cases are drawn on one axis in fig. 6a)"
- id: violation_scale_aux16_case2
  figure: fig6
  experiments: [aux16_case2]
  statement: "aux16: ||A^T(q) q'||_inf of order 1e-6 (fig. 6a, CASE 2)"
  metric: scalar_scaled
  args: {experiment: aux16_case2, name: violation_max}
  paper: 1.0e-6
  unit: rad/s
  tolerance: {range: [1.0e-7, 1.0e-5]}
  source: fig. 6a
  note: >-
    physical rate mismatch; fails (3.3e-2 rad/s): a spring of 9.025 N m/rad between motor and link of an
    arm with ~1-3 kg m^2 about joint 1 gives rate mismatches of ~1e-2 rad/s in a 2 s motion, under every
    declared alternative (NOTES.md)
  controls:
    - id: rigid_arm
      overrides: [model.K=1.0e11, model.C=1.0e4, integrator=radau_hold]
      why: "CASE 1's spring on CASE 2's run (the two are on one axis in fig. 6a)"
- id: violation_scale_aux16N_case1
  figure: fig6
  experiments: [aux16N_case1]
  statement: "aux16N: ||A^T(q) q'||_inf of order 1e-10 (fig. 6b)"
  metric: scalar_scaled
  args: {experiment: aux16N_case1, name: violation_max}
  paper: 1.0e-10
  unit: rad/s
  tolerance: {range: [1.0e-11, 1.0e-9]}
  source: fig. 6b
  note: >-
    physical rate mismatch; fig. 6b's axis (0 to ~2e-10) read as order 1e-10. Fails by about one order:
    ~1.7e-12 rad/s, the same as aux16 and aux02 (set by K = 1e11, not by the controller). Depends on
    rotor_inertia: J_m = 1 kg m^2 gives 1.14e-11 (inside, as does aux16 CASE 1 then: no drop either)
  controls:
    - id: case2_spring
      overrides: [model.K=9.025, model.C=6.650, integrator=rk4]
      why: "the other case's spring (the two cases are drawn on one axis in fig. 6b)"
- id: violation_printed_formula_drop_case1
  figure: fig6
  experiments: []
  statement: "the scale in Fig. 6b (1e-10) is lower than in Fig. 6a (1e-6), read as the printed A(q) evaluated literally"
  paper: 1.0e4
  unit: "-"
  source: sec. V, fig. 6; A(q) of sec. II item (ii)
  status: not-reproducible
  reason: >-
    the printed A(q) = (I - S_b (S_b^T S_b)^-1 S_b^T) S_b (S_b^T S_b)^-1 (S_b = J_b^-1) is zero by
    construction, so ||A^T q'|| evaluated in floating point is rounding, largest next to the singular
    start (cond(J_b) 1e10-1e12); its size follows the order of operations of our code, not the controller.
    Measured as a claim (aux16 over aux16N, CASE 1, >= 100 to pass) it went 0.24 -> 0.31 -> 0.047 and its
    CASE 2 control 5.1e16 -> 0.20 -> 4.4 across changes that moved every physical signal by < 3e-7
    relative (issue 20: the model terms' order, the LP map, Clarabel's iterative refinement): no verdict
    on it could mean anything. Fig. 6 still draws the series (NOTES.md, "Claims on rounding")
- id: violation_printed_formula_scale_aux16_case1
  figure: fig6
  experiments: []
  statement: "aux16: ||A^T(q) q'||_inf of order 1e-6 (fig. 6a), the printed A(q) evaluated as written"
  paper: 1.0e-6
  unit: rad/s
  source: fig. 6a; A(q) of sec. II item (ii)
  status: not-reproducible
  reason: >-
    rounding of a quantity zero by construction (violation_printed_formula_drop_case1): measured as a
    claim in [1e-7, 1e-5] it gave 1.6e-6, 8.9e-7, 9.4e-7 (pass) and its CASE 2 control 1.2e12, 4.9e-6,
    3.0e-5, so its verdict went reproduced -> weak -> reproduced with our floating-point order alone; it
    also flipped with inputs that do not touch the kinematics (T_s = 20 ms: 8.7e-8; R = 1: 1.8e-5). The
    paper's order 1e-6 is consistent with rounding of this kind and says nothing about the flexibility
- id: violation_printed_formula_scale_aux16N_case1
  figure: fig6
  experiments: []
  statement: "aux16N: ||A^T(q) q'||_inf of order 1e-10 (fig. 6b), the printed A(q) evaluated as written"
  paper: 1.0e-10
  unit: rad/s
  source: fig. 6b; A(q) of sec. II item (ii)
  status: not-reproducible
  reason: >-
    rounding of a quantity zero by construction (violation_printed_formula_drop_case1): measured as a
    claim in [1e-11, 1e-9] it gave 6.6e-6, 2.9e-6, 2.0e-5 (fail) as our order of operations changed; a
    fail of rounding against the paper's rounding is no evidence either way
- id: polya_certificate_exists
  figure: polya
  experiments: [polya]
  kind: check
  statement: "if p is positive on the simplex, all coefficients of p (sum theta)^N_p are positive for N_p large enough"
  metric: scalar
  args: {experiment: polya, name: polya_degree_a}
  paper: 3
  unit: "-"
  tolerance: {abs: 0}
  source: Theorem 1
  note: >-
    check of our Polya code on a polynomial with a closed-form answer (p = t1^2 - t1 t2 + t2^2, min 1/4:
    smallest N_p = 3), not a result of the paper's experiments
- id: polya_p3_bound_valid
  figure: polya
  experiments: [polya]
  kind: check
  statement: "P3: N_p > d(d-1)/2 L_max/L_min - d makes all coefficients positive"
  metric: scalar
  args: {experiment: polya, name: bound_minus_degree_a}
  paper: ">= 0"
  unit: "-"
  tolerance: {range: [0.0, null]}
  source: Algorithm 1, step P3
  note: "check: the P3 (Powers-Reznick) bound minus the smallest working degree, on the same polynomial (a theorem on our code)"
- id: polya_no_certificate_negative
  figure: polya
  experiments: [polya]
  kind: check
  statement: "a polynomial negative somewhere on the simplex gets no certificate"
  metric: scalar
  args: {experiment: polya, name: certificate_b}
  paper: 0
  unit: "-"
  tolerance: {abs: 0}
  source: Theorem 1 (converse)
  note: >-
    check, a tautology: non-negative coefficients imply p >= 0 on the simplex, so a polynomial negative
    at the centre (p = (t1 - t2)^2 - 0.01 (t1 + t2)^2) can have no certificate; searched up to N_p = 60
