# Checkable statements of fat2010 (sec. 3). Each metric is a function in repro.metrics; tolerances are
# stated, never widened to pass. Causes of failures: NOTES.md ("Deviations").
- id: fig2_converges_to_circle
  figure: fig2
  experiments: [adaptive]
  statement: "the end-point trajectory converges nicely to the desired trajectory"
  metric: max_abs
  args: {experiment: adaptive, signals: [e_x, e_y], t_min: 8.0}
  paper: 0.0
  unit: m
  tolerance: {abs: 0.01}
  source: sec. 3, fig. 2
  note: "steady error over the last 2 s of the 10 s run; 'very small' read as below 1 cm; full reference model (7); needs K_d = diag(5, 5) instead of the printed 0.1 and gamma_g = 500 (NOTES.md, secs. 5-6; the printed gain: claim fig2_printed_kd_converges)"
- id: fig2_printed_kd_converges
  figure: adaptive_printed_kd_xy
  experiments: [adaptive_printed_kd]
  statement: "the end-point trajectory converges nicely to the desired trajectory (with the printed K_d = diag(0.1, 0.1))"
  metric: max_abs
  args: {experiment: adaptive_printed_kd, signals: [e_x, e_y], t_min: 8.0}
  paper: 0.0
  unit: m
  tolerance: {abs: 0.01}
  source: sec. 3, fig. 2
  note: "the same 1 cm threshold as fig2_converges_to_circle; full reference model (tau_d', tau_d'' from the estimated dynamics), other gains as delivered. A lightly damped 3 Hz oscillation of the s loop (damping K_d + about 1-2 N m s/rad from the uncompensated h) decays slowly: below 2 cm only from t = 16 s in a 20 s run (NOTES.md, secs. 2a, 5-6)"
- id: fig3_transient_vanishes_quickly
  figure: fig3
  experiments: [adaptive]
  statement: "the transient response vanishes very quickly"
  metric: settling_time_norm
  args: {experiment: adaptive, signals: [e_x, e_y], threshold: 0.02}
  paper: "small"
  unit: s
  tolerance: {range: [0.0, 3.0]}
  source: sec. 3, fig. 3
  note: "time after which the end-point error stays below 2 cm; 'quickly' read as within 3 s of 10 s"
- id: fig5_D11_within_axis
  figure: fig5
  experiments: [adaptive]
  statement: "the estimates remain bounded (fig. 5 axis D11 in 0..0.8)"
  metric: signal_range_fraction_inside
  args: {experiment: adaptive, signal: D11_hat, low: 0.0, high: 0.8}
  paper: 1.0
  unit: "-"
  tolerance: {range: [0.95, 1.0]}
  source: fig. 5
- id: fig5_D12_within_axis
  figure: fig5
  experiments: [adaptive]
  statement: "fig. 5 axis D12 in -0.1..0.25"
  metric: signal_range_fraction_inside
  args: {experiment: adaptive, signal: D12_hat, low: -0.1, high: 0.25}
  paper: 1.0
  unit: "-"
  tolerance: {range: [0.95, 1.0]}
  source: fig. 5
- id: fig5_D21_within_axis
  figure: fig5
  experiments: [adaptive]
  statement: "fig. 5 axis D21 in -0.05..0.3"
  metric: signal_range_fraction_inside
  args: {experiment: adaptive, signal: D21_hat, low: -0.05, high: 0.3}
  paper: 1.0
  unit: "-"
  tolerance: {range: [0.95, 1.0]}
  source: fig. 5
  note: "D^21 dips to -0.053 in the first 0.5 s (the large initial s), then stays in the axis (NOTES.md, sec. 6)"
- id: fig5_D22_within_axis
  figure: fig5
  experiments: [adaptive]
  statement: "fig. 5 axis D22 in 0.09..0.12"
  metric: signal_range_fraction_inside
  args: {experiment: adaptive, signal: D22_hat, low: 0.09, high: 0.12}
  paper: 1.0
  unit: "-"
  tolerance: {range: [0.95, 1.0]}
  source: fig. 5
  note: "D^22 starts at 0.1 (our initial weights, not printed) and swings over [0.07, 0.25] in the first seconds; it is not persistently excited (NOTES.md, sec. 6)"
- id: estimates_bounded
  figure: fig6
  experiments: [adaptive]
  statement: "some estimates do not converge to their actual values but remain bounded"
  metric: max_abs_each
  args: {experiment: adaptive, signals: [D11_hat, D12_hat, D21_hat, D22_hat, C11_hat, C12_hat, C21_hat,
                                         C22_hat, g1_hat, g2_hat, h1_hat, h2_hat]}
  paper: "bounded"
  unit: "mixed (kg m^2, kg m^2/s, N m)"
  tolerance: {range: [0.0, 100.0]}
  source: sec. 3, figs. 5-8
- id: model_D22
  figure: fig5
  experiments: [adaptive]
  statement: "true D22 = m2 lc2^2 + I2 = 0.1172 kg m^2"
  metric: signal_max
  args: {experiment: adaptive, signal: D22}
  paper: 0.1172
  unit: kg m^2
  tolerance: {abs: 1.0e-4}
  source: fig. 5 (model check)
- id: model_D11_min
  figure: fig5
  experiments: [adaptive]
  statement: "true D11 ranges over about [0.28, 0.84] (lower end)"
  metric: signal_min
  args: {experiment: adaptive, signal: D11}
  paper: 0.28
  unit: kg m^2
  tolerance: {abs: 0.05}
  source: fig. 5 (model check)
  note: "0.28 = a1 - 2 a3 needs q2 = pi; along the run q2 stays in [0.28, 1.94] (NOTES.md, sec. 6)"
- id: model_D11_max
  figure: fig5
  experiments: [adaptive]
  statement: "true D11 ranges over about [0.28, 0.84] (upper end)"
  metric: signal_max
  args: {experiment: adaptive, signal: D11}
  paper: 0.84
  unit: kg m^2
  tolerance: {abs: 0.05}
  source: fig. 5 (model check)
- id: tau_r0_first
  figure: fig4
  experiments: [adaptive]
  statement: "tau_r(0) = [-0.39, 0.72] equal to tau_d(0) (first entry)"
  metric: initial_value
  args: {experiment: adaptive, signal: tau_r1}
  paper: -0.39
  unit: N m
  tolerance: {abs: 0.1}
  source: sec. 3
  note: "ours is -K_d s(0) + D^(0) v'(0) with our K_d = 5 (17.6 N m); with the printed K_d = 0.1 and zero weights it is 0.339, the paper's size with the opposite sign (NOTES.md, secs. 1 and 6)"
- id: known_robot_converges
  figure: known_xy
  experiments: [known]
  statement: "sec. 2.A: with D, C, g known, e -> 0 as t -> infinity"
  metric: max_abs
  args: {experiment: known, signals: [e_x, e_y], t_min: 8.0}
  paper: 0.0
  unit: m
  tolerance: {abs: 0.01}
  source: sec. 2.A
