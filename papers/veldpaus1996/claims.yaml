# Checkable statements of Veldpaus (1996). Each metric is a function in repro.metrics; tolerances are
# stated, never widened to pass. The causes of failures are in NOTES.md ("Deviations from the paper").
- id: fig3_error_max
  figure: fig3
  experiments: [fig3]
  statement: "maximum (periodical) tracking error of 5 mm"
  metric: max_abs
  args: {experiment: fig3, signals: [e_x, e_y], scale: 1000.0}
  paper: 5.0
  unit: mm
  tolerance: {rel: 0.5}
  source: sec. 5.2
  note: "same order; the size depends on the gains, which the scan lost (NOTES.md, Gains)"
- id: fig3_error_not_decaying
  figure: fig3
  experiments: [fig3]
  statement: "the tracking error does not asymptotically approach zero (it is periodic)"
  metric: decay_ratio
  args: {experiment: fig3, signals: [e_x, e_y], early: [2.0, 4.0], late: [6.0, 8.0]}
  paper: 1.0
  unit: "-"
  tolerance: {range: [0.8, 1.25]}
  source: sec. 5.2
- id: fig3_negative_x_larger
  figure: fig3
  experiments: [fig3]
  statement: "the tracking error is larger for negative x than for positive x"
  metric: error_ratio_negative_positive_x
  args: {experiment: fig3, t_min: 2.0}
  paper: "> 1"
  unit: "-"
  tolerance: {range: [1.0, null]}
  source: sec. 5.2
  note: "the paper blames 'numerical problems' for the asymmetry (NOTES.md)"
- id: fig4_passes_point_time
  figure: fig4
  experiments: [fig4]
  statement: "after three seconds the point (x, y) = (-0.1, 0) is passed"
  metric: closest_approach_time
  args: {experiment: fig4, point: [-0.1, 0.0], t_min: 2.0, t_max: 4.0}
  paper: 3.0
  unit: s
  tolerance: {abs: 0.25}
  source: sec. 5.3
- id: fig4_passes_point_distance
  figure: fig4
  experiments: [fig4]
  statement: "the point (-0.1, 0), part of the desired trajectory, is passed"
  metric: closest_approach_distance
  args: {experiment: fig4, point: [-0.1, 0.0], t_min: 2.0, t_max: 4.0}
  paper: 0.0
  unit: m
  tolerance: {abs: 0.01}
  source: sec. 5.3
  note: "passed at 11 mm at t = 3.0 s; our error after an initial error decays (lost gains; NOTES.md, Deviations)"

- id: fig4_circle_radius
  figure: fig4
  experiments: [fig4]
  statement: "afterwards an approximated circle of radius 0.1 m is described"
  metric: circle_fit
  args: {experiment: fig4, quantity: radius, t_min: 4.0}
  paper: 0.1
  unit: m
  tolerance: {rel: 0.1}
  source: sec. 5.3
- id: fig4_circle_center_shift
  figure: fig4
  experiments: [fig4]
  statement: "... with centre point (x, y) = (0.75, 0), which is not the desired trajectory"
  metric: circle_fit
  args: {experiment: fig4, quantity: center_x, t_min: 4.0}
  paper: 0.075
  unit: m
  tolerance: {abs: 0.025}
  source: sec. 5.3
  note: "printed '(0.75, 0)'; read as 0.075 m, the only value inside the figure's x axis [-0.2, 0.2]"
- id: fig4_y_over_x_error
  figure: fig4
  experiments: [fig4]
  statement: "the error is entirely in x, y is tracked (almost) perfectly: max|e_y| << max|e_x| after the transient"
  metric: error_ratio
  args: {experiment: fig4, numerator: [e_y], denominator: [e_x], t_min: 4.0}
  paper: 0.0
  unit: "-"
  tolerance: {range: [0.0, 0.2]}
  source: sec. 5.3
  note: "our y error is about a quarter of the x error, not zero (NOTES.md, Deviations)"

- id: fig5_rk_does_not_improve
  figure: fig5
  experiments: [fig5, fig3]
  statement: "RK does not improve on Euler (a worse performance than experiment one)"
  metric: ratio_of_max_abs
  args: {numerator: fig5, denominator: fig3, signals: [e_x, e_y], t_min: 2.0}
  paper: "> 1"
  unit: "-"
  tolerance: {range: [1.0, null]}
  source: sec. 5.4
  note: "our adaptive RK is accurate: smaller error than Euler; the paper blames its own 'numerical problems' (NOTES.md, Deviations)"

- id: fig5_negative_x_larger
  figure: fig5
  experiments: [fig5]
  statement: "the negative x-coordinate has a larger amplitude (error) than the positive"
  metric: error_ratio_negative_positive_x
  args: {experiment: fig5, t_min: 2.0}
  paper: "> 1"
  unit: "-"
  tolerance: {range: [1.0, null]}
  source: sec. 5.4
  note: "with an accurate integrator the asymmetry the paper calls numerical does not appear (NOTES.md, Deviations)"

- id: fig6_like_fig4
  figure: fig6
  experiments: [fig6, fig4]
  statement: "the realised trajectory is practically identical to the one of the second experiment"
  metric: rms_difference
  args: {a: fig6, b: fig4, signals: [x, y]}
  paper: 0.0
  unit: m
  tolerance: {abs: 0.005}
  source: sec. 5.5
- id: fig6_passes_point_time
  figure: fig6
  experiments: [fig6]
  statement: "after 2.5 seconds the point (x, y) = (0, 0.1) is passed"
  metric: closest_approach_time
  args: {experiment: fig6, point: [0.0, 0.1], t_min: 2.0, t_max: 3.0}
  paper: 2.5
  unit: s
  tolerance: {abs: 0.25}
  source: sec. 5.5
- id: fig6_y_over_x_error
  figure: fig6
  experiments: [fig6]
  statement: "again the y-coordinate is tracked perfectly while x is not"
  metric: error_ratio
  args: {experiment: fig6, numerator: [e_y], denominator: [e_x], t_min: 4.0}
  paper: 0.0
  unit: "-"
  tolerance: {range: [0.0, 0.2]}
  source: sec. 5.5
  note: "as fig4: our y error is about a quarter of the x error (NOTES.md, Deviations)"

- id: floquet_edge_of_stability
  figure: floquet
  experiments: [floquet]
  statement: "the reference equation (9) is on the edge of stability: |multipliers| = 1"
  metric: floquet_max_modulus_deviation
  args: {experiment: floquet}
  paper: 0.0
  unit: "-"
  tolerance: {abs: 1.0e-6}
  source: sec. 7
- id: floquet_multipliers_equal_one
  figure: floquet
  experiments: [floquet]
  statement: "after one period (T = 2 s) the eigenvalues of Phi(T) are both equal to one"
  metric: floquet_max_distance_from_one
  args: {experiment: floquet}
  paper: 0.0
  unit: "-"
  tolerance: {abs: 0.05}
  source: sec. 7
  note: "|mu| = 1 holds, but mu = exp(+-0.92i) at k = 0.46 N/m; both equal 1 only as k -> 0 (NOTES.md, sec. 5 and 9)"

- id: fig7_error_small
  figure: fig7
  experiments: [fig7]
  statement: "errors are small (axis x 10^-3 m, up to about 6e-3 m)"
  metric: max_abs
  args: {experiment: fig7, signals: [e_x, e_y]}
  paper: 0.006
  unit: m
  tolerance: {range: [0.0, 0.006]}
  source: sec. 8.4
- id: fig7_error_not_decaying
  figure: fig7
  experiments: [fig7]
  statement: "during 20 s it could not be shown that the errors decrease to zero"
  metric: decay_ratio
  args: {experiment: fig7, signals: [e_x, e_y], early: [0.0, 5.0], late: [15.0, 20.0]}
  paper: "not << 1"
  unit: "-"
  tolerance: {range: [0.5, null]}
  source: sec. 8.4
- id: fig7_residual_nonzero
  figure: fig7
  experiments: [fig7]
  statement: "with the off-line periodic reference the right-hand side of the error equation (24) is not zero"
  metric: max_abs
  args: {experiment: fig7, signals: [residual]}
  paper: "> 0"
  unit: N m
  tolerance: {range: [1.0e-6, null]}
  source: sec. 8.7
- id: fig8_error_not_decaying
  figure: fig8
  experiments: [fig8]
  statement: "the initial tracking error does not decrease"
  metric: decay_ratio
  args: {experiment: fig8, signals: [e_x, e_y], early: [0.0, 5.0], late: [35.0, 40.0]}
  paper: ">= 1"
  unit: "-"
  tolerance: {range: [0.5, null]}
  source: sec. 8.5
  note: "with the periodic orbit of eq. (21) our error decays; with the linear BVP reference it does not (NOTES.md, Deviations)"

- id: fig8_x_drifts
  figure: fig8
  experiments: [fig8]
  statement: "x increases drastically (axis up to several metres over 40 s)"
  metric: max_abs
  args: {experiment: fig8, signals: [x]}
  paper: "several"
  unit: m
  tolerance: {range: [1.0, null]}
  source: sec. 8.5
  note: "x stays within 0.15 m (0.35 m with the linear BVP reference); the paper's drift of metres is not reproduced"

- id: fig8_y_tracked
  figure: fig8
  experiments: [fig8]
  statement: "again, the y-coordinate is tracked well"
  metric: error_ratio
  args: {experiment: fig8, numerator: [e_y], denominator: [e_x], t_min: 5.0}
  paper: 0.0
  unit: "-"
  tolerance: {range: [0.0, 0.2]}
  source: sec. 8.5
  note: "y is not tracked better than x in our fig8 (NOTES.md, Deviations)"
