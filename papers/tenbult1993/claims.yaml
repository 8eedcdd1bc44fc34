# Checkable statements of Tenbult (1993), chapter 3 (simulations) and chapter 4 (hardware, not
# reproducible). Tolerances are the paper's printed evidence (axis, number, word), read in each claim's
# note and in NOTES.md ("Claims", "Controls, kinds and assumptions"), never widened to pass. Each
# reproduction claim has negative controls: plausible wrong readings under which it must fail; the
# unprinted inputs are declared in conf/paper/tenbult1993.yaml (paper.assumptions).
- id: fig4_error_within_axis
  figure: fig4
  experiments: [fig4]
  statement: "with e(0) = 0 and direct adaptation, the tracking errors stay within the fig. 4 axis (1e-2)"
  metric: max_abs
  args: {experiment: fig4, signals: [e_s, e_e]}
  paper: 0.01
  unit: "m, rad"
  tolerance: {range: [0.001, 0.01]}
  source: sec. 3.2.1, fig. 4
  note: "norm of [e_s, e_e] over the run (0-50 s, the panel's span), two-sided to the order of magnitude of the axis. A reproduction again (was a check): the trajectory is now chosen by criteria that do not read this axis (NOTES.md, 'Desired trajectory'); the first pass had selected it by this very axis"
  controls:
    - id: p0_true
      overrides: ["controller.p0=[3.0,3.0,15.0,5.0]"]
      why: "the caption's garbled 'Q(O)=Q' read as p^(0) = p (the true parameters) instead of p^(0) = 0"
    - id: gamma_1
      overrides: ["controller.Gamma=[1.0,1.0,1.0,1.0]"]
      why: "the caption's 'r=10' read as Gamma = 1 (the composite runs' gain)"
- id: fig6_error_within_axis
  figure: fig6
  experiments: [fig6]
  statement: "k = 1e4, no initial errors: tracking errors within the fig. 6 axis (2e-2)"
  metric: max_abs
  args: {experiment: fig6, signals: [e_s, e_e]}
  paper: 0.02
  unit: "m, rad"
  tolerance: {range: [0.002, 0.02]}
  source: sec. 3.2.1, fig. 6
  note: "max ||[e_s, e_e]|| over the run; the printed axis +-0.02 bounds the size to an order of magnitude, so [0.002, 0.02] (was [0, 0.02])"
  controls:
    - id: p0_true
      overrides: ["controller.p0=[3.0,3.0,15.0,5.0]"]
      why: "the caption's garbled 'Q(O)=Q' read as p^(0) = p (the true parameters) instead of p^(0) = 0"
    - id: gamma_1
      overrides: ["controller.Gamma=[1.0,1.0,1.0,1.0]"]
      why: "the caption's 'r=10' read as Gamma = 1 (the composite runs' gain)"
- id: fig6_p3_plus_p4
  figure: fig6
  experiments: [fig6]
  statement: "the total constant inertia (p(3) + p(4) = 20) is estimated correctly"
  metric: tail_mean
  args: {experiment: fig6, signals: [p3_hat, p4_hat], last: 5.0}
  paper: 20.0
  unit: kg m^2
  tolerance: {rel: 0.05}
  source: sec. 3.2.1, fig. 6
  note: "mean of p^3 + p^4 over the last 5 s of the run (45-50 s: fig. 6 now runs the 50 s of its estimate panel). Fails (9.5): on the chosen trajectory (0.7 rad/s, A_e = 0.5) the direct law has not identified p3 + p4 within 50 s (||p~(50 s)|| = 13.7 on fig. 4); the first pass's faster w = 2 gave 19.8. Depends on the excitation the lost trajectory (3.3) gave"
  controls:
    - id: gamma_1
      overrides: ["controller.Gamma=[1.0,1.0,1.0,1.0]"]
      why: "the caption's 'r=10' read as Gamma = 1: a tenfold slower adaptation"
- id: fig6_p4_not_identified
  figure: fig7
  experiments: [fig7]
  statement: "a large spring constant k results in the impossibility to estimate the true motor rotor inertia p(4)"
  metric: tail_relative_error
  args: {experiment: fig7, signal: p4_hat, "true": 5.0, last: 10.0}
  paper: "> 0.1"
  unit: "-"
  tolerance: {range: [0.1, null]}
  source: sec. 3.2.1, figs. 6 and 7
  note: "relative error of p^4 over the last 10 s of the k = 1e4 run with large initial errors (fig. 7, 50 s), where p^1, p^2 (2.8, 2.7 vs 3) and p^3 + p^4 (19.4 vs 20) are identified, so p^4 alone is not (was: on fig. 6 at 20 s, where p^1..p^3 are not identified either, a hollow pass). >= 10 % counts as not identified; the control k = 10 (fig. 5) identifies p^4 to 8 %. Depends on the integration tolerance: with atol = tol. (the absolute-type threshold nearer the paper's integrator) p^4 ends within 2.3 % of p4 and the claim fails; 10,000x tighter it holds (0.31; NOTES.md, \"The integration tolerance declared\")"
  controls:
    - id: k_10
      overrides: [model.k=10.0]
      why: "'k=10.000' read with a decimal point (k = 10, the stiffness of fig. 5): a soft transmission, where p4 is identified"
    - id: k_100
      overrides: [model.k=100.0]
      why: "'k=lOOOO' with two characters lost (k = 100)"
- id: error_range_independent_of_k
  figure: sweep_k
  experiments: [fig5, sweep_k100, sweep_k1000, fig7, sweep_k100000]
  statement: "k is varied from 10 to 1e5: the range in which the resulting position errors fluctuate is independent of the magnitude of the stiffness k (fig. 5 vs fig. 7)"
  metric: max_abs_spread
  args: {experiments: [fig5, sweep_k100, sweep_k1000, fig7, sweep_k100000], signals: [e_s, e_e], t_min: 40.0}
  paper: 1.0
  unit: "-"
  tolerance: {range: [1.0, 10.0]}
  source: sec. 3.2.1, figs. 5 and 7
  note: "largest over smallest max ||e|| over 40-50 s across the five k of the sweep; 'independent' read as the same order of magnitude (within a factor 10, a reading fixed before the runs, NOTES 'Claims'). Merges error_range_independent_of_k (k = 1e4 over k = 10, 1.94) and error_range_independent_of_k_1e5 (k = 1e5 over k = 10, 1.23): one statement, one claim"
  controls:
    - id: adaptation_off
      overrides: [controller.adaptation=none]
      why: "the non-adaptive CTCRC with the printed p^(0) = 0 held (sec. 3.2.1 adapts; a reader could take the k study for the law (2.5) alone)"
- id: fig5_error_after_transient
  figure: fig5
  experiments: [fig5]
  statement: "large initial errors, Lambda(t): after the transient the tracking errors are small"
  metric: max_abs
  args: {experiment: fig5, signals: [e_s, e_e], t_min: 40.0}
  paper: "1e-4 .. 1e-3"
  unit: "m, rad"
  tolerance: {range: [1.0e-4, 1.0e-3]}
  source: sec. 3.2.1, figs. 5 and 7 (40-50 s zoom panels)
  note: "max ||e|| over 40-50 s, the window of the zoom panels (figure zoom_40_50). The zoom panels' axes are printed with their exponent lost (fig. 7: '10 x10-''); read as of order 1e-3 (the review's reading, 1e-3 and 2e-4), so [1e-4, 1e-3]. Fails on the chosen trajectory (2.1e-3, with p^ far from p at 50 s); passed on the first pass's trajectory (2.8e-4)"
  controls:
    - id: p0_true
      overrides: ["controller.p0=[3.0,3.0,15.0,5.0]"]
      why: "the caption's 'Q(O)=Q' read as p^(0) = p (the true parameters)"
    - id: gamma_1
      overrides: ["controller.Gamma=[1.0,1.0,1.0,1.0]"]
      why: "the caption's 'r=10' read as Gamma = 1"
- id: fig5_p3_plus_p4
  figure: fig5
  experiments: [fig5]
  statement: "the total constant inertia p(3) + p(4) = 20 is estimated correctly"
  metric: tail_mean
  args: {experiment: fig5, signals: [p3_hat, p4_hat], last: 10.0}
  paper: 20.0
  unit: kg m^2
  tolerance: {rel: 0.05}
  source: sec. 3.2.1 (stated for fig. 6, k = 1e4; checked here at k = 10 and, in a sweep, per k)
  note: "mean of p^3 + p^4 over the last 10 s (40-50 s). Fails on the chosen trajectory (12.6: p3 + p4 not identified in 50 s by the slower, smaller motion); passed on the first pass's (19.4)"
  controls:
    - id: gamma_1
      overrides: ["controller.Gamma=[1.0,1.0,1.0,1.0]"]
      why: "the caption's 'r=10' read as Gamma = 1: a tenfold slower adaptation"
- id: fig8_error_within_axis
  figure: fig8
  experiments: [fig8]
  statement: "composite adaptation, no initial errors: tracking errors within the fig. 8 axis (1e-2)"
  metric: max_abs
  args: {experiment: fig8, signals: [e_s, e_e]}
  paper: 0.01
  unit: "m, rad"
  tolerance: {range: [0.001, 0.01]}
  source: sec. 3.2.2, fig. 8
  note: "max ||e|| over the run (0-50 s), two-sided to the order of magnitude of the axis. Passes on the chosen trajectory (0.0029); failed on the first pass's (0.0107 in the first second). The control direct_law passes too (the direct law at Gamma = 1 tracks as well): the claim is about the error bound, not the law"
  controls:
    - id: p0_true
      overrides: ["controller.p0=[3.0,3.0,15.0,5.0]"]
      why: "the caption's 'Q(O)=Q' read as p^(0) = p (the true parameters)"
    - id: direct_law
      overrides: [controller.adaptation=direct]
      why: "the direct law (2.19) at the printed composite gain Gamma = 1"
- id: composite_smoother
  figure: fig10
  experiments: [fig8, fig4, fig9, fig5]
  statement: "both figures (10 and 11) show that composite adaptation results in a smoother behaviour of the parameter vector"
  metric: max_estimate_variation_ratio
  args: {pairs: [[fig8, fig4], [fig9, fig5]]}
  paper: "< 1"
  unit: "-"
  tolerance: {range: [0.0, 1.0]}
  source: sec. 3.2.2, figs. 10 and 11
  note: "GAIN-CONFOUNDED (composite at Gamma = 1, direct at Gamma = 10). The larger of the two ratios of total variation of p^1..p^4 over 0-50 s, composite over direct, without (fig. 10) and with large initial errors (fig. 11). Fails on the chosen trajectory (1.56); passed on the first pass's (0.90). The law's own evidence is composite_smoother_equal_gain and _equal_gain_10"
  controls:
    - id: direct_law
      overrides: [controller.adaptation=direct]
      why: "the direct law (2.19) in the composite runs, at their printed gain Gamma = 1: is the smoothness the law's or the lower gain's (the text: 'could be ascribed to the lower adaptation gain')?"
- id: composite_smoother_equal_gain
  figure: fig10
  experiments: [fig8, fig10_direct_gamma1, fig9, fig11_direct_gamma1]
  statement: "composite adaptation results in a smoother behaviour of the parameter vector (the law, not the gain: both laws at Gamma = 1)"
  metric: max_estimate_variation_ratio
  args: {pairs: [[fig8, fig10_direct_gamma1], [fig9, fig11_direct_gamma1]]}
  paper: "< 1"
  unit: "-"
  tolerance: {range: [0.0, 0.99]}
  source: sec. 3.2.2, figs. 10 and 11
  note: "issue 16: both laws at Gamma = 1 (fig10_direct_gamma1, fig11_direct_gamma1). 'Smoother' read as at least 1 % less total variation of p^1..p^4 over 0-50 s (0.99: equal laws give exactly 1). Fails (3.2): at equal gain the composite estimates move more (they converge: composite_converges_faster_equal_gain_1), so the total variation counts convergence as roughness"
  controls:
    - id: direct_law
      overrides: [controller.adaptation=direct]
      why: "the direct law in every run: then the pairs are the same law at the same gain, ratio 1"
- id: composite_closer_to_true_no_initial_errors
  figure: fig10
  experiments: [fig8, fig4]
  statement: "composite adaptation gives faster parameter convergence (no initial errors): closer to the true parameters, at the printed gains (gain-confounded)"
  metric: max_estimate_error_ratio
  args: {numerator: fig8, denominator: fig4, "true": [3.0, 3.0, 15.0, 5.0], times: [10.0, 20.0, 30.0, 40.0, 50.0]}
  paper: "< 1"
  unit: "-"
  tolerance: {range: [0.0, 1.0]}
  source: sec. 3.2.2, fig. 10
  note: "GAIN-CONFOUNDED: composite at Gamma = 1 against direct at Gamma = 10 (the printed gains; the law's own evidence is composite_converges_faster_equal_gain_10 and _1). The largest over t = 10, 20, 30, 40, 50 s (the ticks of fig. 10's 0-50 s panels) of ||p^(t) - p||, composite over direct: 0.96 on the chosen trajectory (14.4/15.0 at 10 s ... 12.0/13.7 at 50 s)"
  controls:
    - id: direct_law
      overrides: [controller.adaptation=direct]
      why: "the direct law (2.19) in the composite run at its printed gain Gamma = 1"
- id: composite_to_true_faster_large_errors
  figure: fig11
  experiments: [fig9, fig5]
  statement: "composite adaptation gives faster parameter convergence (to the true parameters, large initial errors), at the printed gains (gain-confounded)"
  metric: max_estimate_error_ratio
  args: {numerator: fig9, denominator: fig5, "true": [3.0, 3.0, 15.0, 5.0], times: [10.0, 20.0, 30.0, 40.0, 50.0]}
  paper: "< 1"
  unit: "-"
  tolerance: {range: [0.0, 1.0]}
  source: sec. 3.2.2, fig. 11
  note: "GAIN-CONFOUNDED: composite at Gamma = 1 against direct at Gamma = 10 (the printed gains; the law's own evidence is composite_converges_faster_equal_gain_10 and _1). The largest over t = 10, 20, 30, 40, 50 s (fig. 11's ticks) of ||p^(t) - p||, composite over direct: 0.49 on the chosen trajectory (4.6/9.3 at 10 s ... 3.8/8.4 at 50 s); failed on the first pass's trajectory (2.57)"
  controls:
    - id: direct_law
      overrides: [controller.adaptation=direct]
      why: "the direct law (2.19) in the composite run at its printed gain Gamma = 1"
- id: composite_converges_faster_equal_gain_10
  figure: fig10_equal_gains
  experiments: [fig10_composite_gamma10, fig4, fig11_composite_gamma10, fig5]
  statement: "composite adaptation gives faster parameter convergence than direct adaptation (the law, not the gain: both at Gamma = 10, figs. 10 and 11)"
  metric: max_pairwise_estimate_error_ratio
  args: {pairs: [[fig10_composite_gamma10, fig4], [fig11_composite_gamma10, fig5]], "true": [3.0, 3.0, 15.0, 5.0], times: [10.0, 20.0, 30.0, 40.0, 50.0]}
  paper: "< 1"
  unit: "-"
  tolerance: {range: [0.0, 0.99]}
  source: sec. 3.2.2, figs. 10 and 11
  note: "issue 16: the composite law at the direct runs' Gamma = 10 (LSODA has none of the explicit integrator's trouble that made the paper lower it). The largest, over both figures' runs (no initial errors, large initial errors) and over t = 10, 20, 30, 40, 50 s (the panels' ticks), of ||p^(t) - p|| composite over direct; 'faster' read as at least 1 % smaller at every tick (equal laws give 1)"
  controls:
    - id: direct_law
      overrides: [controller.adaptation=direct]
      why: "the direct law in every run: each pair is then one law at one gain (ratio about 1)"
- id: composite_converges_faster_equal_gain_1
  figure: fig10_equal_gains
  experiments: [fig8, fig10_direct_gamma1, fig9, fig11_direct_gamma1]
  statement: "composite adaptation gives faster parameter convergence than direct adaptation (the law, not the gain: both at Gamma = 1, figs. 10 and 11)"
  metric: max_pairwise_estimate_error_ratio
  args: {pairs: [[fig8, fig10_direct_gamma1], [fig9, fig11_direct_gamma1]], "true": [3.0, 3.0, 15.0, 5.0], times: [10.0, 20.0, 30.0, 40.0, 50.0]}
  paper: "< 1"
  unit: "-"
  tolerance: {range: [0.0, 0.99]}
  source: sec. 3.2.2, figs. 10 and 11
  note: "issue 16: the direct law at the composite runs' printed Gamma = 1. The largest, over both figures' runs and over t = 10, 20, 30, 40, 50 s, of ||p^(t) - p|| composite over direct; at least 1 % smaller at every tick"
  controls:
    - id: direct_law
      overrides: [controller.adaptation=direct]
      why: "the direct law in every run: each pair is then one law at one gain (ratio about 1)"
- id: composite_smoother_equal_gain_10
  figure: fig10_equal_gains
  experiments: [fig10_composite_gamma10, fig4, fig11_composite_gamma10, fig5]
  statement: "composite adaptation results in a smoother behaviour of the parameter vector (the law, not the gain: both laws at Gamma = 10)"
  metric: max_estimate_variation_ratio
  args: {pairs: [[fig10_composite_gamma10, fig4], [fig11_composite_gamma10, fig5]]}
  paper: "< 1"
  unit: "-"
  tolerance: {range: [0.0, 0.99]}
  source: sec. 3.2.2, figs. 10 and 11
  note: "issue 16: both laws at Gamma = 10. The larger ratio of total variation of p^1..p^4 over 0-50 s, composite over direct, without and with large initial errors. Fails (5.2): the composite estimates travel further because they converge (composite_converges_faster_equal_gain_10: ||p~|| 3.8 against 13.7 at 50 s); total variation does not tell smooth from fast"
  controls:
    - id: direct_law
      overrides: [controller.adaptation=direct]
      why: "the direct law in every run: then the pairs are the same law at the same gain, ratio about 1"
- id: weak_matches_analytical
  figure: fig12
  experiments: [fig12, fig12_analytical]
  statement: "if the initial errors are small, weak differentiation yields similar results as analytical differentiation"
  metric: ratio_of_max_abs
  args: {numerator: fig12, denominator: fig12_analytical, signals: [e_s, e_e]}
  paper: 1.0
  unit: "-"
  tolerance: {range: [0.5, 2.0]}
  source: sec. 3.2.3, fig. 12
  note: "max |e| with a = 100 over that with the analytical derivatives (same Lambda = 20, K_r, Gamma)"
  controls:
    - id: a_10
      overrides: [controller.a_weak=10.0]
      why: "'a = 100' with a lost digit (a = 10): a break frequency below the motor's dynamics"
    - id: a_1
      overrides: [controller.a_weak=1.0]
      why: "a = 1 rad/s, a filter someone might use to suppress noise"
- id: discrete_time_slight_degradation
  figure: fig14
  experiments: [fig14, fig12_analytical]
  statement: "the effect of discontinuity (ZOH, dt = 0.01) results in a slight performance reduction"
  metric: ratio_of_max_abs
  args: {numerator: fig14, denominator: fig12_analytical, signals: [e_s, e_e], t_max: 20.0}
  paper: "slight: 1 .. 4"
  unit: "-"
  tolerance: {range: [1.0, 4.0]}
  source: sec. 3.2.4, fig. 14
  note: "max |e| sampled over continuous, same gains, in [1, 4]: a reduction (> 1) that is slight (<= 4, the ratio of the printed error axes, fig. 14 0.04 over fig. 12 0.02 ... fig. 4 0.01), over the 0-20 s both runs share (fig. 14 now runs the 50 s of its error panel). Passes on the chosen trajectory (1.010: a 1 % reduction) but WEAK: a 20 ms hold (control dt_0_02) passes too, so the bound [1, 4] does not tell the printed hold from twice it"
  controls:
    - id: dt_0_02
      overrides: [integrator.dt=0.02]
      why: "'dt = 0.01' read as 0.02 (a hold twice as long; the text bounds the held interval by a maximum)"
- id: lagrange_fairly_bad
  figure: fig15
  experiments: [fig15]
  statement: "discrete time with Lagrange O(h^2) differentiation (k = 1000): a fairly bad performance, within the fig. 15 axis (0.1)"
  metric: max_abs
  args: {experiment: fig15, signals: [e_s, e_e]}
  paper: "0.01 .. 0.1"
  unit: "m, rad"
  tolerance: {range: [0.01, 0.1]}
  source: sec. 3.2.4, fig. 15
  note: "max ||e|| over the run; 'fairly bad' within the printed axis 0.1, two-sided to its order of magnitude (was [0, 0.1]: a perfect controller passed)"
  controls:
    - id: analytical
      overrides: [controller.derivatives=analytical]
      why: "the analytical q_ur', q_ur'' of the discrete-time runs (fig. 14): the text ascribes the bad performance to the O(h^2) imprecision"
    - id: k_10
      overrides: [model.k=10.0]
      why: "k = 10 of the other figures: the text says k was raised to 1000 'in order to obtain a stable behaviour'"
- id: lagrange_worse_than_analytical
  figure: fig15
  experiments: [fig15, fig15_analytical]
  statement: "the fairly bad performance of fig. 15 is caused by the O(h^2) imprecision of the Lagrange differentiation"
  metric: ratio_of_max_abs
  args: {numerator: fig15, denominator: fig15_analytical, signals: [e_s, e_e]}
  paper: "> 1"
  unit: "-"
  tolerance: {range: [1.1, null]}
  source: sec. 3.2.4, fig. 15
  note: "max ||e|| with Lagrange differentiation over that with the analytical derivatives at the same settings (k = 1000, Lambda = 10, K_r = 10, Gamma = 1, dt = 0.01); 'caused by' read as at least 10 % worse. The sharper form of lagrange_fairly_bad, which is weak (the analytical run is as bad)"
  controls:
    - id: fine_sampling
      overrides: [integrator.dt=0.001]
      why: "a tenfold finer sample: the O(h^2) differentiation error falls a hundredfold, so the Lagrange run should come close to the analytical one"
- id: noise_robust
  figure: fig16_noise
  experiments: [fig16_noise]
  statement: "the robustness against measurement noise is good: errors within the fig. 16 axis (0.04)"
  metric: max_abs
  args: {experiment: fig16_noise, signals: [e_s, e_e]}
  paper: "0.004 .. 0.04"
  unit: "m, rad"
  tolerance: {range: [0.004, 0.04]}
  source: sec. 3.2.5, fig. 16
  note: "max ||e||, two-sided to the order of magnitude of the printed axis (was [0, 0.04])"
  controls:
    - id: p0_true
      overrides: ["controller.p0=[3.0,3.0,15.0,5.0]"]
      why: "the caption's garbled 'Q(O)=Q' read as p^(0) = p (the true parameters) instead of p^(0) = 0"
- id: saturation_robust
  figure: fig16_saturation
  experiments: [fig16_saturation]
  statement: "the robustness against actuator saturation is good: errors within the fig. 16 axis (0.04)"
  metric: max_abs
  args: {experiment: fig16_saturation, signals: [e_s, e_e]}
  paper: "0.004 .. 0.04"
  unit: "m, rad"
  tolerance: {range: [0.004, 0.04]}
  source: sec. 3.2.5, fig. 16
  note: "max ||e|| over 0-50 s, two-sided to the order of magnitude of the printed axis. HOLLOW on the chosen trajectory: the limits |F| <= 10 N, |M| <= 50 N m are never reached (|F| <= 0.9 N, |M| <= 13.8 N m), so the run is the unsaturated loop; the saturation acts on the first pass's trajectory (alternative trajectory/first_pass)"
  controls:
    - id: p0_true
      overrides: ["controller.p0=[3.0,3.0,15.0,5.0]"]
      why: "the caption's garbled 'Q(O)=Q' read as p^(0) = p (the true parameters) instead of p^(0) = 0"
    - id: saturation_x10
      overrides: ["plant.saturation=[100.0,500.0]"]
      why: "'u^T = [10 50]' with a lost zero each (|F| <= 100 N, |M| <= 500 N m): a limit the run never reaches"
- id: saturation_estimates_within_axis
  figure: fig16_saturation
  experiments: [fig16_saturation]
  statement: "robustness against actuator saturation: the estimates stay within the fig. 16 estimate axis (-20 .. 40)"
  metric: peak_abs
  args: {experiment: fig16_saturation, signals: [p1_hat, p2_hat, p3_hat, p4_hat]}
  paper: "4 .. 40"
  unit: "-"
  tolerance: {range: [4.0, 40.0]}
  source: sec. 3.2.5, fig. 16 (estimate panel)
  note: "the largest |p^_i| over the run (0-50 s) against the printed estimate axis. 4.35 on the chosen trajectory, but HOLLOW (weak): the saturation is never reached there (|M| <= 13.8 N m against 50); on the first pass's trajectory the start from p^(0) = 0 held M on its limit and p^4 wound up to 186"
  controls:
    - id: p0_true
      overrides: ["controller.p0=[3.0,3.0,15.0,5.0]"]
      why: "the caption's garbled 'Q(O)=Q' read as p^(0) = p (the true parameters) instead of p^(0) = 0"
    - id: saturation_x10
      overrides: ["plant.saturation=[100.0,500.0]"]
      why: "'u^T = [10 50]' with a lost zero each (|F| <= 100 N, |M| <= 500 N m): a limit the run never reaches"
- id: noise_saturation_robust_realisations
  figure: fig16
  experiments: [fig16, fig16_seed2, fig16_seed3, fig16_seed4, fig16_seed5]
  statement: "the robustness against measurement noise and actuator saturation is good: errors within the fig. 16 axis (0.04), read as: for every noise realisation"
  metric: fraction_within
  args: {experiments: [fig16, fig16_seed2, fig16_seed3, fig16_seed4, fig16_seed5], signals: [e_s, e_e], bound: 0.04}
  paper: 1
  unit: "-"
  tolerance: {range: [1.0, 1.0]}
  source: sec. 3.2.5, fig. 16
  note: "fraction of five noise realisations (seeds 1-5, fixed before the runs as the first five) that run to the end (50 s) with ||e|| <= 0.04. 1.0 on the chosen trajectory, but HOLLOW (weak): neither limit is reached (|F| <= 2.5 N, |M| <= 13.3 N m in the seed-1 run), so this is the noise claim again; on the first pass's trajectory seed 1 diverged at 7.2 s (NOTES.md, fig. 16)"
  controls:
    - id: p0_true
      overrides: ["controller.p0=[3.0,3.0,15.0,5.0]"]
      why: "the caption's garbled 'Q(O)=Q' read as p^(0) = p (the true parameters) instead of p^(0) = 0"
    - id: saturation_x10
      overrides: ["plant.saturation=[100.0,500.0]"]
      why: "'u^T = [10 50]' with a lost zero each (|F| <= 100 N, |M| <= 500 N m): a limit the run never reaches"
- id: friction_robust
  figure: fig17
  experiments: [fig17]
  statement: "though global stability can't be ensured, the robustness properties for structured uncertainties (Coulomb friction in the plant, not in the controller) are good: errors within the fig. 17 axis (0.02)"
  metric: max_abs
  args: {experiment: fig17, signals: [e_s, e_e]}
  paper: "0.002 .. 0.02"
  unit: "m, rad"
  tolerance: {range: [0.002, 0.02]}
  source: sec. 3.2.5, fig. 17
  note: "new (issue 14: the fig. 17 claim that can fail): max ||e|| over the run (20 s) against the printed axis +-0.02, two-sided to its order of magnitude. 0.0137 on the chosen trajectory"
  controls:
    - id: p0_true
      overrides: ["controller.p0=[3.0,3.0,15.0,5.0]"]
      why: "the caption's garbled 'Q(O)=Q' read as p^(0) = p (the true parameters) instead of p^(0) = 0"
    - id: friction_viscous
      overrides: [plant.friction_velocity=1.0]
      why: "the friction read as a smooth (nearly viscous, 0.5 tanh(q')) term instead of 0.5 sign(q')"
- id: friction_estimates_do_not_settle
  figure: fig17
  experiments: [fig17, fig12_analytical]
  kind: check
  statement: "with Coulomb friction in the plant (not in the controller) the estimated parameters do not settle to constants"
  metric: estimate_variation_ratio
  args: {numerator: fig17, denominator: fig12_analytical, t_min: 10.0}
  paper: "> 1"
  unit: "-"
  tolerance: {range: [1.0, null]}
  source: sec. 3.2.5 and ch. 4 ("if the estimates fluctuate ... structured uncertainties such as Coulomb friction")
  note: "check, not evidence: total variation of p^ over 10-20 s with friction over that of the same run without friction. Any disturbance outside the regressor W keeps the gradient law moving (the text's own reason: 'since an additive disturbance is present'); it held for every reading tried: friction read as viscous (plant.friction_velocity=1.0: 2.37), and a control on the friction level is meaningless because it applies to both runs (0.05 on both gives 1.0)"
- id: hw_pd_control
  figure: fig18
  experiments: []
  statement: "experimental results for PD control on the RT-robot"
  status: not-reproducible
  reason: "hardware experiment on the laboratory RT-robot (ch. 4, fig. 18): measured data, not a simulation; the set-up's friction, DC-motor and sampling (5 ms) are not modelled"
  source: ch. 4, fig. 18
- id: hw_slotine_li
  figure: fig19
  experiments: []
  statement: "experimental results for the control law of Slotine and Li"
  status: not-reproducible
  reason: "hardware experiment (ch. 4, fig. 19): measured data of the laboratory set-up"
  source: ch. 4, fig. 19
- id: hw_adaptive_ctcrc
  figure: fig20
  experiments: []
  statement: "adaptive CTCRC gives the best tracking of the three controllers on the set-up"
  status: not-reproducible
  reason: "hardware experiment (ch. 4, fig. 20): the comparison is of measured tracking errors on the set-up (k about 2e4, 5 ms sampling)"
  source: ch. 4, fig. 20
- id: hw_fast_motion
  figure: fig21
  experiments: []
  statement: "similar results can be obtained for fast movements"
  status: not-reproducible
  reason: "hardware experiment (ch. 4, fig. 21): measured data"
  source: ch. 4, fig. 21
- id: hw_estimates_fluctuate
  figure: fig22
  experiments: []
  statement: "on the set-up the estimated parameters fluctuate around a constant value (unmodelled dynamics or Coulomb friction)"
  status: not-reproducible
  reason: "hardware experiment (ch. 4, fig. 22): measured estimates with p^(0) from off-line identification; the simulated counterpart (Coulomb friction in the plant) is claim friction_estimates_do_not_settle"
  source: ch. 4, fig. 22
