# Checkable statements of Raouf, Mohamad, Maarouf (2013). Metrics are functions in repro.metrics; the
# tolerances are stated, never widened to pass. Causes of failures: NOTES.md, "Deviations from the paper".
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
  note: "root-found from the eigenvalues of A_f0 (bisection); 0.92 is read as printed to two decimals"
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
  note: >-
    fails: the paper's link-1 test (eigenvalues of (40), i.e. M33 - alpha1 beta1 M31 = 0) gives 1.64 for
    this model (1.60-1.64 along the triangle), outside [0, 1); the coupled 4x4 linear part gives 0.912 and
    the whole hierarchical closed loop 1.04 (NOTES.md, "Critical weight of link 1")
- id: alpha2_c_closed_loop
  figure: closed_loop
  experiments: [closed_loop]
  statement: "alpha2 > alpha2c destabilises the loop (the hierarchical closed loop's own threshold)"
  metric: scalar
  args: {experiment: closed_loop, name: alpha2_c_closed_loop}
  paper: 0.92
  unit: "-"
  tolerance: {abs: 0.01}
  source: sec. 4.3, prop. 4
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
  note: "fails: the whole closed loop with the paper's laws turns unstable at alpha1 = 1.04 (NOTES.md)"
- id: alpha2_c_is_singular_weight
  figure: fig6
  experiments: [stability]
  statement: "the eigenvalues change sign where M44 - alpha2 beta2 M42 = 0 (prop. 1, eq. 25)"
  metric: scalar_gap
  args: {experiment: stability, a: alpha2_c, b: alpha2_c_formula}
  paper: 0.0
  unit: "-"
  tolerance: {abs: 1.0e-9}
  source: props. 1, 3-4
- id: alpha2_below_singular_along_motion
  figure: fig8
  experiments: [fig8]
  statement: "alpha2 = 0.9 < alpha2c respects alpha2 != M44/(beta2 M42) (eq. 25) along the motion"
  metric: signal_min
  args: {experiment: fig8, signal: alpha_c2}
  paper: "> 0.9"
  unit: "-"
  tolerance: {range: [0.9, null]}
  source: sec. 5
- id: alpha1_below_singular_along_motion
  figure: fig8
  experiments: [fig8]
  statement: "alpha1 = 0.8 < alpha1c respects alpha1 != M33/(beta1 M31) (eq. 34) along the motion"
  metric: signal_min
  args: {experiment: fig8, signal: alpha_c1}
  paper: "> 0.8"
  unit: "-"
  tolerance: {range: [0.8, null]}
  source: sec. 5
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
- id: Q_rates_in_fig9_range
  figure: fig9
  experiments: [fig8]
  statement: "virtual velocities within +-2 rad/s (largest |Q1'|, |Q2'|)"
  metric: max_abs_each
  args: {experiment: fig8, signals: [Q1_dot, Q2_dot]}
  paper: "<= 2"
  unit: rad/s
  tolerance: {range: [0.0, 2.0]}
  source: fig. 9c-d
- id: Q_accelerations_in_fig9_range
  figure: fig9
  experiments: [fig8]
  statement: "virtual accelerations within +-4 rad/s^2 (largest |Q1''|, |Q2''| desired)"
  metric: max_abs_each
  args: {experiment: fig8, signals: [Q1_ddot_d, Q2_ddot_d]}
  paper: "<= 4"
  unit: rad/s^2
  tolerance: {range: [0.0, 4.0]}
  source: fig. 9e-f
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
- id: e_r1_bound
  figure: fig11
  experiments: [fig8]
  statement: "joint-1 tracking error within the printed axis +-5e-3 rad"
  metric: max_abs_each
  args: {experiment: fig8, signals: [e_r1]}
  paper: "<= 5e-3"
  unit: rad
  tolerance: {range: [0.0, 5.0e-3]}
  source: fig. 11a
- id: e_r2_bound
  figure: fig11
  experiments: [fig8]
  statement: "joint-2 tracking error within the printed axis -1e-2..5e-3 rad (fraction of samples)"
  metric: signal_range_fraction_inside
  args: {experiment: fig8, signal: e_r2, low: -1.0e-2, high: 5.0e-3}
  paper: 1.0
  unit: "-"
  tolerance: {range: [1.0, 1.0]}
  source: fig. 11b
- id: workspace_tracking
  figure: fig8
  experiments: [fig8]
  statement: "good tracking of the desired trajectory in the workspace"
  metric: max_abs
  args: {experiment: fig8, signals: [e_x, e_y], scale: 1000.0}
  paper: "<= 10 (chosen)"
  unit: mm
  tolerance: {range: [0.0, 10.0]}
  source: sec. 5, figs. 8, 11e-f
  note: "criterion chosen: the largest tip error below a tenth of the 0.1 m edge (the axes of fig. 11e-f are lost)"
- id: alpha2_above_diverges
  figure: alpha2_above
  experiments: [alpha2_above]
  statement: "alpha2 above alpha2c: the internal dynamics of link 2 are unstable (implied by props. 3-4)"
  metric: scalar
  args: {experiment: alpha2_above, name: diverged}
  paper: 1.0
  unit: "-"
  tolerance: {range: [1.0, 1.0]}
  source: sec. 4.3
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
