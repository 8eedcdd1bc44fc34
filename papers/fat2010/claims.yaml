# Checkable statements of fat2010 (sec. 3). Each metric is a function in repro.metrics; tolerances are
# the paper's printed evidence read as stated in each note, never widened to pass. kind: check = true by
# construction of our inputs, tuned against the claim, or a model/numerics check (not counted as
# reproduced). Controls: plausible wrong readings under which a reproduction claim must fail. Causes of
# failures and which assumption they depend on: NOTES.md ("Deviations", "Controls, kinds and assumptions").

# --- fig. 2-3: tracking ---------------------------------------------------------------------------------
- id: fig2_converges_to_circle
  figure: fig2
  experiments: [adaptive]
  statement: "the end-point trajectory converges nicely to the desired trajectory (printed K_d = diag(0.1, 0.1))"
  metric: max_abs
  args: {experiment: adaptive, signals: [e_x, e_y], t_min: 8.0}
  paper: 0.0
  unit: m
  tolerance: {abs: 0.01}
  source: sec. 3, fig. 2
  controls:
    - id: no_adaptation
      overrides: [controller.gamma_D=1.0e-9, controller.gamma_C=1.0e-9, controller.gamma_g=1.0e-9, controller.gamma_h=1.0e-9]
      why: "adaptation off: the FAT estimates frozen at their initial weights (D^ = diag(0.5, 0.1), g^ = 0)"
    - id: estimated_rates
      overrides: [controller.derivative_source=estimated, controller.gamma_g=500.0]
      why: "the first reading of the rates: q'' and q''' by inverting D^ in eq. (3), which caps gamma_g (it stalls for gamma_g >= 700; 500 is the largest that ran)"
  note: "'very small' (fig. 2 caption) read as below 1 cm over the last 2 s of the 10 s run (the reading of the first delivery, kept). Run of record (issue 18, second pass): printed K_d, tau_d rates by a differentiator of tau_d, gamma_g = 2000 by the rule of NOTES.md sec. 2b (stability and fig. 3's printed axes, written before its runs; the first pass had seen the oracle rates pass at 2000: disclosed there). The first delivery's K_d = 5 run is the alternative K_d/run_of_record_kd5_estimated"
- id: fig3_transient_vanishes_quickly
  figure: fig3
  experiments: [adaptive]
  statement: "the transient response vanishes very quickly (printed K_d = diag(0.1, 0.1))"
  metric: settling_time_norm
  args: {experiment: adaptive, signals: [e_x, e_y], threshold: 0.02}
  paper: "small"
  unit: s
  tolerance: {range: [0.0, 3.0]}
  source: sec. 3, fig. 3
  controls:
    - id: no_adaptation
      overrides: [controller.gamma_D=1.0e-9, controller.gamma_C=1.0e-9, controller.gamma_g=1.0e-9, controller.gamma_h=1.0e-9]
      why: "adaptation off: the FAT estimates frozen at their initial weights (D^ = diag(0.5, 0.1), g^ = 0)"
    - id: estimated_rates
      overrides: [controller.derivative_source=estimated, controller.gamma_g=500.0]
      why: "the first reading of the rates: q'' and q''' by inverting D^ in eq. (3), which caps gamma_g (it stalls for gamma_g >= 700; 500 is the largest that ran)"
  note: "time after which the end-point error stays below 2 cm, 'quickly' read as within 3 s of fig. 3's 0-10 s panel (the reading of the first delivery, kept); same run of record and disclosure as fig2_converges_to_circle. inf = never below 2 cm for good within 10 s"
- id: kd_quarter_is_not_needed
  figure: sweep_kd
  experiments: [sweep_kd0.1, sweep_kd0.25, sweep_kd1, sweep_kd5]
  statement: "after (14): K_d > (1/4) I; sec. 3 uses K_d = diag(0.1, 0.1): the condition is the proof's, and the printed 0.1 below it tracks as well, to an order of magnitude, as the K_d above it"
  metric: late_error_ratio_to_best
  args: {experiments: [sweep_kd0.1, sweep_kd0.25, sweep_kd1, sweep_kd5], signals: [e_x, e_y], t_min: 8.0}
  paper: 1.0
  unit: "-"
  tolerance: {range: [0.1, 10.0]}
  source: sec. 2.B after (14), sec. 3
  controls:
    - id: reduced_reference_model
      overrides: [controller.reference_model=reduced, controller.gamma_g=500.0]
      why: "the first delivery's reading of (7) without the tau_d', tau_d'' terms (tau_dd read as tau_d; gamma_g 500, the largest its lag allows): there small K_d oscillates (0.30 m at K_d = 0.1 against 9 mm at 5, NOTES.md sec. 6)"
  note: "new (issue 18, second pass). max |e| over 8-10 s at the printed K_d = 0.1 over the smallest such value at K_d = 0.25, 1, 5 (the run of record otherwise); 'as well' read as within a factor 10 either way. K_d > I/4 is the sufficient condition of the chapter's (26) with Q_m = I (NOTES.md sec. 2c); the claim says the loop does not need it, which the chapter's own choice of 0.1 implies"

# --- fig. 5: D estimates ----------------------------------------------------------------------------------
- id: fig5_D_within_axes
  figure: fig5
  experiments: [adaptive]
  statement: "the estimates remain bounded: fig. 5's axes D11 0..0.8, D12 -0.1..0.25, D21 -0.05..0.3, D22 0.09..0.12 bound D^"
  metric: min_fraction_inside_each
  args: {experiment: adaptive, signals: [D11_hat, D12_hat, D21_hat, D22_hat],
         ranges: [[0.0, 0.8], [-0.1, 0.25], [-0.05, 0.3], [0.09, 0.12]]}
  paper: 1.0
  unit: "-"
  tolerance: {range: [0.95, 1.0]}
  source: fig. 5
  controls:
    - id: no_adaptation
      overrides: [controller.gamma_D=1.0e-9, controller.gamma_C=1.0e-9, controller.gamma_g=1.0e-9, controller.gamma_h=1.0e-9]
      why: "adaptation off: D^ = diag(0.5, 0.1) throughout, inside every printed axis (the reading under which the axis claims passed trivially)"
    - id: estimated_rates
      overrides: [controller.derivative_source=estimated, controller.gamma_g=500.0]
      why: "the first reading of the rates (D^ inverted in eq. 3), gamma_g 500"
  note: "one claim for the four panels (they measured one thing: fig5_D11/D12/D21/D22_within_axis before): the smallest over the four elements of the fraction of samples inside the printed axis; 0.95 allows the first-second transient. Run of record (printed K_d, issue 18 second pass): 0.24, D^22 swings over [0.060, 0.469] in the first 6 s (D^21 dips to -0.096). First pass (K_d = 5): 0.48. It passes when D^ is frozen (control no_adaptation): the axes alone do not show adaptation, hence fig5_D_offdiag_dips_below_zero"
- id: fig5_D_offdiag_dips_below_zero
  figure: fig5
  experiments: [adaptive]
  statement: "D^ adapts: fig. 5's D12 and D21 axes reach below zero (to -0.1 and -0.05) although the true D12 = D21 >= 0.066 on the circle"
  metric: max_of_minima
  args: {experiment: adaptive, signals: [D12_hat, D21_hat]}
  paper: "-0.05..-0.005"
  unit: kg m^2
  tolerance: {range: [-0.05, -0.005]}
  source: fig. 5
  controls:
    - id: no_adaptation
      overrides: [controller.gamma_D=1.0e-9, controller.gamma_C=1.0e-9, controller.gamma_g=1.0e-9, controller.gamma_h=1.0e-9]
      why: "adaptation off: D^12 = D^21 = 0 throughout (the reading under which fig5_D_within_axes passed trivially)"
    - id: estimated_rates
      overrides: [controller.derivative_source=estimated, controller.gamma_g=500.0]
      why: "the first reading of the rates (D^ inverted in eq. 3), gamma_g 500: D^ barely moves"
  note: "new (issue 18: 'pair the axis claims with D^ adapts'). Only the estimates can fill the negative parts of these two panels: both minima below zero, the larger of the two minima between the D21 axis' lower end (-0.05) and a tenth of it (-0.005, the order of magnitude). Printed-gain run of record (second pass): -0.084 (D^12 to -0.084, D^21 to -0.096, below the D21 axis): fails from below, where the first pass's K_d = 5 run failed from above (-0.0033)"

# --- figs. 6-8 -------------------------------------------------------------------------------------------
- id: estimates_bounded
  figure: fig6
  experiments: [adaptive]
  kind: check
  statement: "some estimates do not converge to their actual values but remain bounded"
  metric: max_abs_each
  args: {experiment: adaptive, signals: [D11_hat, D12_hat, D21_hat, D22_hat, C11_hat, C12_hat, C21_hat,
                                         C22_hat, g1_hat, g2_hat, h1_hat, h2_hat]}
  paper: "bounded"
  unit: "mixed (kg m^2, kg m^2/s, N m)"
  tolerance: {range: [0.0, 100.0]}
  source: sec. 3, figs. 5-8
  note: "check (numerics: the run finished with finite estimates): the axes of figs. 6-8 are lost in the scan, so no printed size bounds C^, g^, h^; the D^ axes are fig5_D_within_axes. Largest |estimate| 68.4 (g^2 in the first second, gamma_g = 2000; 23.7 in the first delivery's K_d = 5 run)"
- id: fig8_h_approximated
  figure: fig8
  experiments: [adaptive]
  statement: "fig. 8: approximation of vector h (estimate vs real): h^ of (20) approximates h = J q'' + B q'"
  metric: rms_ratio
  args: {experiment: adaptive, estimates: [h1_hat, h2_hat], truths: [h1, h2]}
  paper: 1.0
  unit: "-"
  tolerance: {range: [0.1, 10.0]}
  source: sec. 3, fig. 8
  controls:
    - id: no_h_adaptation
      overrides: [controller.gamma_h=1.0e-9]
      why: "the h approximation off (h^ = 0: the control (16) without h^)"
    - id: off_under_estimated_rates
      overrides: [controller.gamma_h=1.0e-9, controller.derivative_source=estimated, controller.gamma_g=500.0]
      why: "h^ off under the first reading of the rates"
  note: "new (issue 18). Fig. 8 is lost in the scan but for its caption; a figure of the estimate against the real h on one axis is read as h^ of the size of h to an order of magnitude: RMS(h^)/RMS(h) over the 10 s run in [0.1, 10]. With gamma_h = 1e-4 (assumption gamma_h) |h^| <= 0.015 N m while h spans -57..+26 N m on the printed-gain run of record: the h approximation is effectively off, and fig. 8 is reported as not reproduced"

# --- sec. 3: the printed initial reference-model state --------------------------------------------------
- id: tau_r0_magnitude
  figure: fig4
  experiments: [tau_r0_printed_gains]
  kind: check
  statement: "tau_r(0) = [-0.39, 0.72], equal to tau_d(0): the sizes of both entries"
  metric: initial_vector_error
  args: {experiment: tau_r0_printed_gains, signals: [tau_r1, tau_r2], target: [-0.39, 0.72], magnitude: true}
  paper: 0.0
  unit: N m
  tolerance: {abs: 0.0075}
  source: sec. 3
  note: "check (issue 18, second pass): the start phase of the circle (assumption circle_start, 0.228 rad) is fitted to these two sizes (one parameter for two numbers: the residual 0.0071 N m is what the fit leaves). Printed K_d, zero initial weights: tau_d(0) = -K_d s(0), both entries; max_i ||tau_r_i(0)| - |printed_i||. Tolerance: the printed two decimals (0.005) plus K_d Lambda times the rounding of q2(0) = 1.94 (0.0025). Phase 0 (the first delivery) gives [0.339, -0.666]: 0.054 off; the run of record's K_d = 5 would give 32.6, its D^(0) = diag(0.5, 0.1) 0.56"
- id: tau_r0_signed
  figure: fig4
  experiments: [tau_r0_printed_gains]
  statement: "tau_r(0) = [-0.39, 0.72], equal to tau_d(0): with signs"
  metric: initial_vector_error
  args: {experiment: tau_r0_printed_gains, signals: [tau_r1, tau_r2], target: [-0.39, 0.72]}
  paper: 0.0
  unit: N m
  tolerance: {abs: 0.0075}
  source: sec. 3
  controls:
    - id: run_of_record_kd
      overrides: ["controller.K_d=[5.0,5.0]"]
      why: "our run of record's K_d = diag(5, 5) instead of the printed 0.1"
    - id: run_of_record_weights
      overrides: ["controller.D0=[0.5,0.1]"]
      why: "our run of record's initial D^ = diag(0.5, 0.1) instead of zero weights"
  note: "the signs are unexplained: ours are opposite to the printed ones for every start phase of the circle (the best same-sign match over all phases is 0.92 N m off). The text's e = q - q_d is the only reading that gives q' = s + v in (5), and tau_d(0) is a physical torque that does not depend on the error convention"

# --- model checks ---------------------------------------------------------------------------------------
- id: model_D22
  figure: fig5
  experiments: [adaptive]
  kind: check
  statement: "true D22 = m2 lc2^2 + I2 = 0.1172 kg m^2"
  metric: signal_max
  args: {experiment: adaptive, signal: D22}
  paper: 0.1172
  unit: kg m^2
  tolerance: {abs: 1.0e-4}
  source: fig. 5 (model check)
  note: "check: the arithmetic of the printed m2, lc2, I2 (a constant of our model)"
- id: model_D11_min
  figure: fig5
  experiments: [adaptive]
  kind: check
  statement: "along the run true D11 = a1 + 2 a3 cos q2 is smallest at the start, D11(q2 = 1.94) = 0.461 kg m^2"
  metric: signal_min
  args: {experiment: adaptive, signal: D11}
  paper: 0.4611
  unit: kg m^2
  tolerance: {abs: 1.0e-3}
  source: fig. 5 (model check)
  note: "restated (issue 18): the brief's lower end 0.28 = a1 - 2 a3 needs q2 = pi, which this arm never reaches on the circle (q2 stays in [0.32, 1.94]); the range over all q2 is tested in tests/models. Check: our model and the printed q(0)"
- id: model_D11_max
  figure: fig5
  experiments: [adaptive]
  kind: check
  statement: "true D11 ranges over about [0.28, 0.84] (upper end)"
  metric: signal_max
  args: {experiment: adaptive, signal: D11}
  paper: 0.84
  unit: kg m^2
  tolerance: {abs: 0.05}
  source: fig. 5 (model check)
  note: "check: a1 + 2 a3 cos q2 at the smallest q2 of the circle (0.829); fig. 5's D11 axis ends at 0.8, below it"

# --- sec. 2.A --------------------------------------------------------------------------------------------
- id: known_robot_converges
  figure: known_xy
  experiments: [known]
  kind: check
  statement: "sec. 2.A: with D, C, g known, e -> 0 as t -> infinity"
  metric: max_abs
  args: {experiment: known, signals: [e_x, e_y], t_min: 8.0}
  paper: 0.0
  unit: m
  tolerance: {abs: 0.01}
  source: sec. 2.A
  note: "check of our implementation: with the true D, C, g, h the loop is D s' + C s + K_d s = 0 by construction (sec. 2.A has no simulation of its own); K_d = 5 (the first delivery's FAT gain). With the printed 0.1 the error is still 0.12 m at 10 s (known_paper_gains: D/K_d = 1.2-8 s)"
