# Checkable statements of Pena Fernandez (JRC), sec. V. Metrics: repro.metrics.penafernandez_dcsv and
# repro.metrics.common; tolerances are stated, never widened to pass. Causes of failures: NOTES.md.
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
  note: "RMS of the world-frame position error over 0-2 s, aux16 over aux02, CASE 2"
- id: aux16_does_not_reach_end_case2
  figure: fig5
  experiments: [aux16_case2]
  statement: "the end-effector does not reach the end point (aux16, CASE 2)"
  metric: scalar_scaled
  args: {experiment: aux16_case2, name: error_end, scale: 1000.0}
  paper: "> 1"
  unit: mm
  tolerance: {range: [1.0, null]}
  source: sec. V, fig. 5
  note: "distance from the printed end point at t = 2 s; 'not reached' read as more than 1 mm (chosen)"
- id: aux16N_tracks_better_than_aux16_case2
  figure: fig5
  experiments: [aux16N_case2, aux16_case2]
  statement: "after setting N = 3 and N_p = 5 ... the tracking was improved"
  metric: scalar_ratio
  args: {numerator: aux16N_case2, denominator: aux16_case2, name: error_rms}
  paper: "< 1"
  unit: "-"
  tolerance: {range: [0.0, 1.0]}
  source: sec. V, fig. 5
- id: aux16N_tracks_better_than_aux16_case1
  figure: fig5
  experiments: [aux16N_case1, aux16_case1]
  statement: "after setting N = 3 and N_p = 5 ... the tracking was improved (CASE 1)"
  metric: scalar_ratio
  args: {numerator: aux16N_case1, denominator: aux16_case1, name: error_rms}
  paper: "< 1"
  unit: "-"
  tolerance: {range: [0.0, 1.0]}
  source: sec. V, fig. 5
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
    max ||A^T q'||_inf of aux16 over that of aux16N, CASE 2 ('orders of magnitude' read as >= 1e2). Fails:
    with K = 9.025 N m/rad the joint-1 rate mismatch is set by the spring and the torque joint 1 must
    transmit, which the MPC (it only shapes eta, through the rigid computed torque) barely changes (NOTES.md)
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
    fails: with K = 1e11 N m/rad our plant's joint-1 rate mismatch is ~1e-12 rad/s for every controller
    (the deflection is tau/K); the paper's 1e-6 comes from CoppeliaSim's joint model (NOTES.md)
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
    fails: a spring of 9.025 N m/rad between motor and link of an arm with ~1-3 kg m^2 about joint 1 gives
    rate mismatches of ~1e-2 rad/s in a 2 s motion; 1e-6 is not physically reachable with this K (NOTES.md)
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
  note: "fails by about one order: ~1.7e-12 rad/s, the same as aux16 and aux02 (set by K = 1e11, not by the controller)"
- id: polya_certificate_exists
  figure: polya
  experiments: [polya]
  statement: "if p is positive on the simplex, all coefficients of p (sum theta)^N_p are positive for N_p large enough"
  metric: scalar
  args: {experiment: polya, name: polya_degree_a}
  paper: 3
  unit: "-"
  tolerance: {abs: 0}
  source: Theorem 1
  note: "p = t1^2 - t1 t2 + t2^2 (min 1/4 on the simplex): the smallest N_p is 3 (closed form in tests)"
- id: polya_p3_bound_valid
  figure: polya
  experiments: [polya]
  statement: "P3: N_p > d(d-1)/2 L_max/L_min - d makes all coefficients positive"
  metric: scalar
  args: {experiment: polya, name: bound_minus_degree_a}
  paper: ">= 0"
  unit: "-"
  tolerance: {range: [0.0, null]}
  source: Algorithm 1, step P3
  note: "the P3 (Powers-Reznick) bound minus the smallest working degree"
- id: polya_no_certificate_negative
  figure: polya
  experiments: [polya]
  statement: "a polynomial negative somewhere on the simplex gets no certificate"
  metric: scalar
  args: {experiment: polya, name: certificate_b}
  paper: 0
  unit: "-"
  tolerance: {abs: 0}
  source: Theorem 1 (converse)
  note: "p = (t1 - t2)^2 - 0.01 (t1 + t2)^2, negative at the centre; searched up to N_p = 60"
