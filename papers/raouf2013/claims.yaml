# Checkable statements of Raouf, Mohamad, Maarouf (2013). Metrics are functions in repro.metrics; the
# tolerances are the paper's printed evidence (a number's printed digits, an axis), never widened to pass.
# kind: reproduction claims carry negative controls (plausible wrong readings under which they must fail);
# kind: check claims are true by construction of our own inputs or are numerics checks (not counted).
# Causes of failures: NOTES.md, "Deviations from the paper"; controls and assumptions: NOTES.md,
# "Controls, kinds and assumptions".

# --- critical weights (props. 1, 3-5; figs. 6b, 7) -----------------------------------------------------
- id: alpha2_c
  figure: fig6
  experiments: [stability]
  statement: "for the system parameters of Table 1 the critical value of the second link is alpha2c = 0.92"
  metric: scalar
  args: {experiment: stability, name: alpha2_c}
  paper: 0.92
  unit: "-"
  tolerance: {abs: 0.01}
  source: sec. 5, fig. 6b
  kind: reproduction
  controls:
    - id: no_payload
      overrides: [model.m_p=0.0, model.J_p=0.0]
      why: "a bare link 2 (payload left out of the mode shape and the Lagrangian), a simpler model someone might have used"
    - id: payload_inertia_0005
      overrides: [model.J_p=0.005]
      why: "Table 1's payload inertia 0.0005 kg m^2 read with a dropped zero (0.005), a scan misreading"
  note: >-
    root-found from the eigenvalues of A_f0 (bisection); the tolerance is the printed two decimals (0.92
    truncated or rounded: [0.91, 0.93]); ours, 0.9289, prints as 0.92 truncated but 0.93 rounded. It is the singular weight M44/(beta2 M42) of prop. 1 (unit test
    tests/analysis/test_internal_dynamics.py), and M42, M44 do not depend on the configuration, so it is
    the same along the whole motion: the paper's "alpha2 = 0.9 respects (25)" is this claim (the former
    alpha2_below_singular_along_motion and alpha2_c_is_singular_weight are merged into it)
- id: alpha1_c
  figure: fig7
  experiments: [stability]
  statement: "the critical value of the first link is alpha1c = 0.85"
  metric: scalar
  args: {experiment: stability, name: alpha1_c}
  paper: 0.85
  unit: "-"
  tolerance: {abs: 0.01}
  source: sec. 5, fig. 7
  kind: reproduction
  controls:
    - id: no_payload
      overrides: [model.m_p=0.0, model.J_p=0.0]
      why: "no payload at the tip of link 2 (a lighter tip load on link 1's mode), a simpler model"
  note: >-
    fails: the paper's link-1 test (eigenvalues of (40), i.e. M33 - alpha1 beta1 M31 = 0) gives 1.64 for
    this model (1.60-1.64 along the triangle, so the paper's "alpha1 = 0.8 respects (34)" holds for us
    only because our alpha1_c is far above the paper's; the former alpha1_below_singular_along_motion is
    merged here), outside [0, 1); the coupled 4x4 linear part gives 0.912 and the whole hierarchical
    closed loop 1.04; no declared alternative (motor-2 mass, damping, gains, trajectory) brings it to
    0.85 (NOTES.md, "Stability analysis" and "Controls, kinds and assumptions")
- id: alpha1_c_closed_loop
  figure: closed_loop
  experiments: [closed_loop]
  statement: "alpha1 > alpha1c destabilises the loop (the hierarchical closed loop's own threshold)"
  metric: scalar
  args: {experiment: closed_loop, name: alpha1_c_closed_loop}
  paper: 0.85
  unit: "-"
  tolerance: {abs: 0.01}
  source: sec. 4.4, prop. 5
  kind: reproduction
  controls:
    - id: payload_point_mass
      overrides: [model.J_p=0.0]
      why: "the payload as a point mass (Table 1's inertia 0.0005 kg m^2 dropped), a simpler model"
  note: "fails: the whole closed loop with the paper's laws turns unstable at alpha1 = 1.04 (NOTES.md)"
- id: alpha2_c_closed_loop
  figure: closed_loop
  experiments: [closed_loop]
  statement: "(check, ours) the whole hierarchical closed loop, linearised at rest, turns unstable at the alpha2_c of the internal dynamics"
  metric: scalar
  args: {experiment: closed_loop, name: alpha2_c_closed_loop}
  paper: 0.92
  unit: "-"
  tolerance: {abs: 0.01}
  source: sec. 4.3, prop. 4
  kind: check
  note: >-
    a check that the analysis is about the simulated loop (REVIEW q. 10): it measures the same m~2 = 0 as
    alpha2_c (0.928885 vs 0.928886), so it is not a second reproduction of 0.92

# --- the time-varying internal dynamics along the periodic reference (issue 17) ---------------------------
- id: internal_dynamics_floquet_stable
  figure: floquet
  experiments: [floquet]
  statement: "props. 4-5: for alpha = (0.8, 0.9) the origin of the flexible error dynamics x_f' = A_f(t) x_f (49), (58) is uniformly asymptotically stable"
  metric: scalar
  args: {experiment: floquet, name: floquet_max_used}
  paper: "< 0"
  unit: "1/s"
  tolerance: {range: [null, -1.0e-6]}
  source: sec. 4.3-4.4, props. 4-5, eqs. (49), (53), (58)-(59)
  kind: reproduction
  controls:
    - id: undamped
      overrides: ["model.zeta=[0.0,0.0]"]
      why: "no structural damping (the paper prints none): the frozen A_f0 is then marginal and the time-varying Coriolis terms decide"
  note: >-
    the largest Floquet exponent log|mu|/T over both links of the periodic A_f(t) computed from the model
    along the triangle (the paper's Delta(t) -> 0 is false on a periodic motion: Delta does not decay);
    the tolerance is the sign (1e-6 1/s, far above the numerics: the exponents' sum matches the mean
    trace of A_f(t) to 3e-13 (1e-8 with the former route), Liouville). Frozen-time and Floquet agree here (NOTES.md, "Time-varying
    internal dynamics")
- id: alpha2_c_floquet
  figure: floquet
  experiments: [floquet]
  statement: "alpha2c = 0.92: the weight at which the internal dynamics of link 2 along the motion lose stability"
  metric: scalar
  args: {experiment: floquet, name: alpha2_c_floquet}
  paper: 0.92
  unit: "-"
  tolerance: {abs: 0.01}
  source: sec. 5, fig. 6b, prop. 4
  kind: reproduction
  controls:
    - id: no_payload
      overrides: [model.m_p=0.0, model.J_p=0.0]
      why: "a bare link 2 (payload left out of the mode shape and the Lagrangian), a simpler model someone might have used"
  note: >-
    the first weight with a Floquet exponent > 0 of the periodic A_f(t) (grid 0.05, bisection to 1e-4),
    not the frozen A_f0 at the first vertex (alpha2_c); both are the singular weight M44/(beta2 M42),
    which does not depend on the configuration
- id: alpha1_c_floquet
  figure: floquet
  experiments: [floquet]
  statement: "alpha1c = 0.85: the weight at which the internal dynamics of link 1 along the motion lose stability"
  metric: scalar
  args: {experiment: floquet, name: alpha1_c_floquet}
  paper: 0.85
  unit: "-"
  tolerance: {abs: 0.01}
  source: sec. 5, fig. 7, prop. 5
  kind: reproduction
  controls:
    - id: no_payload
      overrides: [model.m_p=0.0, model.J_p=0.0]
      why: "no payload at the tip of link 2 (a lighter tip load on link 1's mode), a simpler model"
  note: >-
    fails like alpha1_c: the periodic A_f(t) of link 1 is Floquet-stable up to 1.604, the smallest
    singular weight M33/(beta1 M31) along the triangle (above it m~1(t) changes sign during the lap)
- id: floquet_liouville
  figure: floquet
  experiments: [floquet]
  statement: "(numerical check, ours) the Floquet exponents' sum equals the mean trace of A_f(t) (Liouville), link 2 at alpha2 = 0.9"
  metric: scalar_gap
  args: {experiment: floquet, a: alpha2_floquet_sum_used, b: alpha2_mean_trace_used}
  paper: 0.0
  unit: "1/s"
  tolerance: {abs: 1.0e-6}
  source: NOTES.md, Time-varying internal dynamics
  kind: check

# --- the sector bounds of psi, eqs. (47)-(52) (issue 17) --------------------------------------------------
- id: sector_small_gain
  figure: sector
  experiments: [sector]
  statement: "prop. 4: psi(t, y) lies in the sector (52) and the connection (50) of the linear part with psi is asymptotically stable"
  metric: scalar
  args: {experiment: sector, name: small_gain_margin}
  paper: "> 1"
  unit: "-"
  tolerance: {range: [1.0, null]}
  source: sec. 4.3, prop. 4, eqs. (50)-(52)
  kind: reproduction
  controls:
    - id: undamped
      overrides: ["model.zeta=[0.0,0.0]"]
      why: "no structural damping (the paper prints none): the resonance of G(s) is then unbounded (margin 0)"
  note: >-
    the margin 1 / (k sup|G(jw)|) (> 1: small gain) with k = sup_t(|a| + |b|) the sector gain of (52) reconstructed from the model
    (NOTES.md, "Sector bounds of psi") and G(s) of fig. 6a at alpha2 = 0.9: the circle criterion for a
    symmetric sector [-k, k] with a stable G (a sufficient condition, ours; the paper argues passivity
    instead, which its G with a position output does not have: nyquist_right_half_plane)
- id: sector_bound_52
  figure: sector
  experiments: [sector]
  statement: "(check, ours) psi(t, y) of (51) stays in the sector (52): |psi| <= k |y| along the motion for |y| <= 0.5 rad"
  metric: scalar
  args: {experiment: sector, name: sector_ratio_max}
  paper: "<= 1"
  unit: "-"
  tolerance: {range: [0.0, 1.0]}
  source: sec. 4.3, eqs. (51)-(52)
  kind: check
  note: "true by the identity (51) once g is a first harmonic of q_r2 (its residual at other angles is stored: harmonic_residual)"

# --- the critical weights in simulation (issue 17) ---------------------------------------------------------
- id: alpha2_c_simulated
  figure: alpha2_above
  experiments: [alpha2_0p91, alpha2_0p93, fig8]
  statement: "alpha2 < alpha2c = 0.92 tracks and alpha2 > alpha2c diverges: simulated at 0.91 and 0.93"
  metric: tracking_bracket
  args: {stable: alpha2_0p91, unstable: alpha2_0p93, reference: fig8, signals: [e_r1, e_r2], factor: 10.0}
  paper: 1.0
  unit: "-"
  tolerance: {range: [1.0, 1.0]}
  source: sec. 4.3, props. 3-4, sec. 5
  kind: reproduction
  controls:
    - id: exact_coupling
      overrides: [controller.coupling=exact]
      why: "the exact MIMO linearisation of both outputs in place of the hierarchical laws (26), (35): a reading of sec. 4 that keeps the link coupling"
    - id: no_payload
      overrides: [model.m_p=0.0, model.J_p=0.0]
      why: "a bare link 2 (no payload), a simpler model"
  note: >-
    1 when the lap at 0.91 tracks and the run at 0.93 does not ("tracks": no divergence and the largest
    joint error within ten times that of fig8, the same motion at alpha = (0.8, 0.9)); the bracket is the paper's 0.92 +- its last
    printed digit; it replaces the single run at 0.95 (former alpha2_above_diverges,
    which the experiment alpha2_above and its figure still show)
- id: alpha1_above_paper_loses_tracking
  figure: closed_loop
  experiments: [alpha1_0p90, fig8]
  statement: "alpha1 above alpha1c = 0.85 destabilises the loop: simulated at alpha1 = 0.90 (alpha2 = 0.9)"
  metric: tracking_lost
  args: {experiment: alpha1_0p90, reference: fig8, signals: [e_r1, e_r2], factor: 10.0}
  paper: 1.0
  unit: "-"
  tolerance: {range: [1.0, 1.0]}
  source: sec. 4.4, prop. 5, sec. 5
  kind: reproduction
  controls:
    - id: exact_coupling
      overrides: [controller.coupling=exact]
      why: "the exact MIMO linearisation of both outputs (the coupled linear part loses stability at alpha1 = 0.912)"
  note: >-
    1 when the lap diverges or its largest joint error is more than ten times that of fig8 (the same
    motion at alpha1 = 0.8); the paper's alpha1_c implies that above 0.85; a tracking lap at 0.90 is the strongest evidence against
    0.85 for this model
- id: alpha1_c_simulated
  figure: closed_loop
  experiments: [alpha1_1p03, alpha1_1p10, fig8]
  statement: "(check, ours) the simulated loop tracks at alpha1 = 1.03 and loses tracking at 1.10, around the linearised closed loop's 1.041"
  metric: tracking_bracket
  args: {stable: alpha1_1p03, unstable: alpha1_1p10, reference: fig8, signals: [e_r1, e_r2], factor: 10.0}
  paper: "1 (ours: closed_loop 1.041)"
  unit: "-"
  tolerance: {range: [1.0, 1.0]}
  source: NOTES.md, "Stability analysis"
  kind: check
  note: >-
    a check of our closed-loop linearisation by simulation, not a number the paper prints; at 1.05 the
    unstable mode grows too slowly to show within the lap (max |e_r1| 1.8e-3 against 1.7e-3 at 0.8),
    at 1.10 e_r1 reaches 0.49 rad

# --- figures 9-11 -----------------------------------------------------------------------------------------
- id: Q1_in_fig9_range
  figure: fig9
  experiments: [fig8]
  statement: "virtual coordinate Q1 within the printed axis -0.5..-0.1 rad (fraction of samples)"
  metric: signal_range_fraction_inside
  args: {experiment: fig8, signal: Q1, low: -0.5, high: -0.1}
  paper: 1.0
  unit: "-"
  tolerance: {range: [1.0, 1.0]}
  source: fig. 9a
  kind: check
  note: "the triangle's vertices were chosen to fit this axis, and Q comes from rigid inverse kinematics: true by construction"
- id: Q2_in_fig9_range
  figure: fig9
  experiments: [fig8]
  statement: "virtual coordinate Q2 within the printed axis 2..2.3 rad"
  metric: signal_range_fraction_inside
  args: {experiment: fig8, signal: Q2, low: 2.0, high: 2.3}
  paper: 1.0
  unit: "-"
  tolerance: {range: [1.0, 1.0]}
  source: fig. 9b
  kind: check
  note: "the triangle's vertices were chosen to fit this axis: true by construction"
- id: Q_rates_in_fig9_range
  figure: fig9
  experiments: [fig8]
  statement: "virtual velocities within +-2 rad/s (largest |Q1'|, |Q2'|), to an order of magnitude"
  metric: max_abs_each
  args: {experiment: fig8, signals: [Q1_dot, Q2_dot]}
  paper: "<= 2"
  unit: rad/s
  tolerance: {range: [0.2, 2.0]}
  source: fig. 9c-d
  kind: check
  note: >-
    a property of our chosen trajectory alone (rigid inverse kinematics of the triangle and its timing
    law), not of the model or controller; two-sided to an order of magnitude below the printed axis
    (was [0, 2]); an auto-scaled +-2 axis would put the paper's peak in (1, 2], ours is 0.54 (assumption
    timing_law)
- id: Q_accelerations_in_fig9_range
  figure: fig9
  experiments: [fig8]
  statement: "virtual accelerations within +-4 rad/s^2 (largest |Q1''|, |Q2''| desired), to an order of magnitude"
  metric: max_abs_each
  args: {experiment: fig8, signals: [Q1_ddot_d, Q2_ddot_d]}
  paper: "<= 4"
  unit: rad/s^2
  tolerance: {range: [0.4, 4.0]}
  source: fig. 9e-f
  kind: check
  note: >-
    a property of our chosen trajectory alone; two-sided to an order of magnitude (was [0, 4]); an
    auto-scaled -4..2 / +-4 axis would put the paper's peak in (2, 4], ours is 1.56 (assumption timing_law)
- id: q_r1_in_fig10_range
  figure: fig10
  experiments: [fig8]
  statement: "rigid coordinate q_r1 within the printed axis -0.5..-0.1 rad"
  metric: signal_range_fraction_inside
  args: {experiment: fig8, signal: q_r1, low: -0.5, high: -0.1}
  paper: 1.0
  unit: "-"
  tolerance: {range: [1.0, 1.0]}
  source: fig. 10c
  kind: check
  note: "q_r1 = Q1 - beta1 q_f1 with |beta1 q_f1| < 1e-2 rad: follows from the trajectory chosen to fit fig. 9a"
- id: q_r2_in_fig10_range
  figure: fig10
  experiments: [fig8]
  statement: "rigid coordinate q_r2 within the printed axis 2..2.3 rad"
  metric: signal_range_fraction_inside
  args: {experiment: fig8, signal: q_r2, low: 2.0, high: 2.3}
  paper: 1.0
  unit: "-"
  tolerance: {range: [1.0, 1.0]}
  source: fig. 10d
  kind: check
  note: "q_r2 = Q2 - beta2 q_f2 with |beta2 q_f2| < 1e-3 rad: follows from the trajectory chosen to fit fig. 9b"
- id: e_r1_bound
  figure: fig11
  experiments: [fig8]
  statement: "joint-1 tracking error of the size of the printed axis +-5e-3 rad (to an order of magnitude)"
  metric: max_abs_each
  args: {experiment: fig8, signals: [e_r1]}
  paper: "<= 5e-3"
  unit: rad
  tolerance: {range: [5.0e-4, 5.0e-3]}
  source: fig. 11a
  kind: reproduction
  controls:
    - id: rigid_arm
      overrides: [model.EI=1.0e4, integrator.method=Radau]
      why: >-
        a (nearly) rigid arm, EI 1000 times Table 1's: the flexibility the paper studies switched off.
        Integrated with Radau: LSODA at the paper's rtol 1e-6 leaves errors of 2e-6 rad at its own noise
        (6e-6, 5e-6; 24572 Jacobians in 4 s), Radau agrees with itself at 1000 x tighter tolerances to 0.1 %
        (NOTES.md, "Negative controls")
    - id: collocated_output
      overrides: [controller.alpha1=0.0, controller.alpha2=0.0]
      why: "the naive collocated output y = q_r (alpha = 0), the simpler design the paper improves on"
  note: "two-sided (was [0, 5e-3]): the printed axis +-5e-3 rad bounds the size to an order of magnitude"
- id: e_r2_bound
  figure: fig11
  experiments: [fig8]
  statement: "joint-2 tracking error of the size of the printed axis -1e-2..5e-3 rad (to an order of magnitude)"
  metric: max_abs_each
  args: {experiment: fig8, signals: [e_r2]}
  paper: "-1e-2..5e-3"
  unit: rad
  tolerance: {range: [1.0e-3, 1.0e-2]}
  source: fig. 11b
  kind: reproduction
  controls:
    - id: rigid_arm
      overrides: [model.EI=1.0e4, integrator.method=Radau]
      why: "a (nearly) rigid arm, EI 1000 times Table 1's (integrated with Radau, as for e_r1_bound)"
    - id: collocated_output
      overrides: [controller.alpha1=0.0, controller.alpha2=0.0]
      why: "the naive collocated output y = q_r (alpha = 0)"
  note: >-
    two-sided largest |e_r2| (was: the fraction of samples inside [-1e-2, 5e-3], which any error below
    5e-3 passes): the axis, with ticks every 5e-3 and its lower limit at -1e-2, bounds the size to an order
    of magnitude
- id: workspace_tracking
  figure: fig8
  experiments: [fig8]
  statement: "(check, ours) good tracking of the desired trajectory in the workspace"
  metric: max_abs
  args: {experiment: fig8, signals: [e_x, e_y], scale: 1000.0}
  paper: "<= 10 (chosen)"
  unit: mm
  tolerance: {range: [0.0, 10.0]}
  source: sec. 5, figs. 8, 11e-f
  kind: check
  note: >-
    a threshold of our own (a tenth of the 0.1 m edge; the axes of fig. 11e-f are lost), so not evidence;
    the paper's "good tracking" has no printed size
- id: nyquist_right_half_plane
  figure: fig6
  experiments: [nyquist]
  statement: "the Nyquist diagram of A_f lies in the right half-plane"
  metric: scalar
  args: {experiment: nyquist, name: min_re}
  paper: ">= 0"
  unit: "-"
  tolerance: {range: [0.0, null]}
  source: sec. 4.3, fig. 6a
  kind: reproduction
  controls:
    - id: heavy_damping
      overrides: ["model.zeta=[0.01,0.7]"]
      why: "a heavily damped link-2 mode (zeta 0.7, not printed), which shrinks the resonance loop"
  note: >-
    fails: G(s) = alpha2 beta2 / (m~ s^2 + D s + K) with the position output of prop. 3 has Re G < 0 above
    omega = sqrt(K/m~) for any damping (relative degree 2); the paper's plot axes suggest a circle, which
    no reading of B_f, C_f printed reproduces (NOTES.md, "Nyquist diagram")
- id: solver_independent
  figure: fig11
  experiments: [fig8, radau]
  statement: "(numerical check, ours) the closed loop does not depend on the stiff solver: LSODA vs Radau"
  metric: rms_difference
  args: {a: fig8, b: radau, signals: [e_r1, e_r2, e_f1, e_f2]}
  paper: 0.0
  unit: "-"
  tolerance: {abs: 1.0e-6}
  source: NOTES.md, Integration
  kind: check
