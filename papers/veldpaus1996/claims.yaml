# Checkable statements of Veldpaus (1996). Each metric is a function in repro.metrics; tolerances are the
# paper's printed evidence (an axis, a number, a word) read as each note says, never widened to pass.
# kind: check = true by construction of our own inputs or a numerics agreement (not counted as reproduced).
# controls: plausible wrong readings under which a reproduction claim should fail (issue 14); the
# assumptions they touch are declared in conf/paper/veldpaus1996.yaml (paper.assumptions).
# NOTES.md, "Controls, kinds and assumptions", has the outcome of every control and alternative.

# ---------------------------------------------------------------------------------------------- fig3
- id: fig3_error_max
  figure: fig3
  experiments: [fig3]
  kind: reproduction
  statement: "the tracking error does not approach zero: a periodical error of maximum 5 mm remains"
  metric: max_abs
  args: {experiment: fig3, signals: [e_x, e_y], scale: 1000.0, t_min: 4.0}
  paper: 5.0
  unit: mm
  tolerance: {rel: 0.5}
  source: sec. 5.2
  note: >-
    the size and the persistence in one claim (was fig3_error_max over 0-8 s and fig3_error_not_decaying,
    a late/early ratio that is near 1 for any periodic error): the max over the last two periods. 5 mm
    +-50 % is the printed number, read to the half; the size depends on the lost gains: K_P x 3 (2.44 mm)
    and Lambda x 2 (2.33 mm) fall just below the range (assumption gains)
  controls:
    - id: continuous_controller
      overrides: [integrator=rk45, integrator.hold=false]
      why: "the continuous-time loop of sec. 4 (no 100 Hz sampling): the theory says the error vanishes"
    - id: kp_x10
      overrides: ["controller.K_P=[1000,1000,1]"]
      why: "a proportional gain ten times ours (the paper's gains are lost; a value someone might use)"
- id: fig3_negative_x_larger
  figure: fig3
  experiments: [fig3]
  kind: reproduction
  statement: "the tracking error is larger for negative x than for positive x"
  metric: error_ratio_negative_positive_x
  args: {experiment: fig3, t_min: 2.0}
  paper: "> 1"
  unit: "-"
  tolerance: {range: [1.0, null]}
  source: sec. 5.2
  note: "the paper attributes the asymmetry to 'numerical problems'; ours is 5 %, and gone at K_P x 10"
  controls:
    - id: kp_x10
      overrides: ["controller.K_P=[1000,1000,1]"]
      why: "a proportional gain ten times ours (the paper's gains are lost)"
    - id: frictionless
      overrides: ["model.w=[0,0,0]"]
      why: "the simpler model without Table 1's Coulomb friction"
- id: fig3_input_small
  figure: fig3
  experiments: [fig3]
  kind: reproduction
  statement: "the system input remains very small (input axis -0.5 .. 0.5 N m)"
  metric: max_abs_each
  args: {experiment: fig3, signals: [u1, u2]}
  paper: 0.5
  unit: N m
  tolerance: {range: [0.05, 0.5]}
  source: sec. 5.2, fig. 3 (input panel)
  note: >-
    each input inside the printed axis, to an order of magnitude below it. Ours peaks at about 1 N m
    (M*_xx = 37 kg at the circle's 1 m/s^2 is 0.37 N m, the 30 N rim friction 0.3 N m); no declared
    alternative brings it inside (0.91 to 2.5 N m): robust within what we declared
  controls:
    - id: frictionless
      overrides: ["model.w=[0,0,0]"]
      why: "the simpler model without Table 1's Coulomb friction"
    - id: kp_x10
      overrides: ["controller.K_P=[1000,1000,1]"]
      why: "a proportional gain ten times ours"

# ---------------------------------------------------------------------------------------------- fig4
- id: fig4_passes_point_time
  figure: fig4
  experiments: [fig4]
  kind: check
  statement: "after three seconds the point (x, y) = (-0.1, 0) is passed"
  metric: closest_approach_time
  args: {experiment: fig4, point: [-0.1, 0.0], t_min: 2.0, t_max: 4.0}
  paper: 3.0
  unit: s
  tolerance: {abs: 0.25}
  source: sec. 5.3
  note: >-
    check: the desired circle's phase and direction were read from this instant and fig6's 2.5 s, so the
    desired path is at (-0.1, 0) at 3 s by construction; any controller that tracks passes
- id: fig4_passes_point_distance
  figure: fig4
  experiments: [fig4]
  kind: reproduction
  statement: "the point (-0.1, 0), part of the desired trajectory, is passed"
  metric: closest_approach_distance
  args: {experiment: fig4, point: [-0.1, 0.0], t_min: 2.0, t_max: 4.0}
  paper: 0.0
  unit: m
  tolerance: {abs: 0.01}
  source: sec. 5.3
  note: >-
    1 cm is our reading of "passed" on the printed X-Y axis [-0.2, 0.2] m (a line width). Passed at 11 mm
    at t = 3.0 s; it passes with K_P x 3 (5.5 mm) or a start at rest on the circle (assumptions gains,
    initial_error_start), and under the continuous-controller control (9.9 mm)
  controls:
    - id: continuous_controller
      overrides: [integrator=rk45, integrator.hold=false]
      why: "the continuous-time loop of sec. 4 (no 100 Hz sampling)"
    - id: frictionless
      overrides: ["model.w=[0,0,0]"]
      why: "the simpler model without Table 1's Coulomb friction"
- id: fig4_circle_radius
  figure: fig4
  experiments: [fig4]
  kind: check
  statement: "afterwards an approximated circle of radius 0.1 m is described"
  metric: circle_fit
  args: {experiment: fig4, quantity: radius, t_min: 4.0}
  paper: 0.1
  unit: m
  tolerance: {rel: 0.1}
  source: sec. 5.3
  note: >-
    check: the desired circle has radius 0.1 m, so every controller that tracks it passes (no plausible
    wrong reading fails it); the informative part of the sentence is the centre (fig4_circle_center_shift)
- id: fig4_circle_center_shift
  figure: fig4
  experiments: [fig4]
  kind: reproduction
  statement: "... with centre point (x, y) = (0.75, 0), which is not the desired trajectory"
  metric: circle_fit
  args: {experiment: fig4, quantity: center_x, t_min: 4.0}
  paper: 0.075
  unit: m
  tolerance: {abs: 0.025}
  source: sec. 5.3
  note: >-
    printed '(0.75, 0)'; read as 0.075 m, the only value inside the figure's x axis [-0.2, 0.2] (a dropped
    '0' of the scan); +-25 mm is a quarter of the radius. Ours -7 mm: the error decays instead
  controls:
    - id: continuous_controller
      overrides: [integrator=rk45, integrator.hold=false]
      why: "the continuous-time loop of sec. 4 (no 100 Hz sampling)"
    - id: kp_x10
      overrides: ["controller.K_P=[1000,1000,1]"]
      why: "a proportional gain ten times ours"
- id: fig4_y_over_x_error
  figure: fig4
  experiments: [fig4, fig6]
  kind: reproduction
  statement: >-
    the error is entirely in x, y is tracked (almost) perfectly (fig4); again y is tracked perfectly while
    x is not (fig6): max|e_y| << max|e_x| after the transient in both
  metric: max_error_ratio
  args: {experiments: [fig4, fig6], numerator: [e_y], denominator: [e_x], t_min: 4.0}
  paper: 0.0
  unit: "-"
  tolerance: {range: [0.0, 0.2]}
  source: secs. 5.3, 5.5
  note: >-
    fig4's and fig6's statements in one claim (was fig4_y_over_x_error and fig6_y_over_x_error: one
    quantity, fig6 being practically fig4); the larger of the two ratios. 0.2 is our reading of "<<"
    ("entirely", "perfectly"). Ours about a quarter; it passes (0.13) at k = 460 N/m (assumption k_units)
  controls:
    - id: frictionless
      overrides: ["model.w=[0,0,0]"]
      why: "the simpler model without Table 1's Coulomb friction"
    - id: kp_x10
      overrides: ["controller.K_P=[1000,1000,1]"]
      why: "a proportional gain ten times ours"
- id: fig4_gain_raised_unstable
  figure: fig4
  experiments: [fig4_kp_x10]
  kind: reproduction
  statement: >-
    the results could not be improved by tuning because of instability occurring when the proportional
    controller parameters are increased in order to reduce the tracking error
  metric: diverged
  args: {experiment: fig4_kp_x10}
  paper: 1.0
  unit: "-"
  tolerance: {range: [1.0, 1.0]}
  source: secs. 5.3, 5.5, 5.6
  note: >-
    1 = the Euler run of fig4 with K_P raised tenfold diverges. A tenfold raise is our reading of
    "increased in order to reduce the tracking error" (it brings fig4's late error from 11 to 4.5 mm);
    ours stays bounded; K_P x 100 diverges at 0.67 s under Euler and not with a continuous controller.
    Only the torsional stiffness passes it, where every Euler run diverges whatever the gains
  controls:
    - id: continuous_controller
      overrides: [integrator=rk45, integrator.hold=false]
      why: "the continuous-time loop of sec. 4: no sampling, so no sampling instability"
    - id: frictionless
      overrides: ["model.w=[0,0,0]"]
      why: "the simpler model without Table 1's Coulomb friction"

# ---------------------------------------------------------------------------------------------- fig5
- id: fig5_rk_does_not_improve
  figure: fig5
  experiments: [fig5, fig3]
  kind: reproduction
  statement: "RK does not improve on Euler (a worse performance than experiment one)"
  metric: ratio_of_max_abs
  args: {numerator: fig5, denominator: fig3, signals: [e_x, e_y], t_min: 2.0}
  paper: "> 1"
  unit: "-"
  tolerance: {range: [1.0, null]}
  source: sec. 5.4
  note: >-
    our adaptive RK with the input held over 10 ms is accurate: smaller error than Euler (0.32 to 0.72)
    under every declared alternative that runs (the torsional stiffness diverges under Euler); exact
    sign() friction did not finish an RK run and is untested. The paper blames its own numerics
  controls:
    - id: frictionless
      overrides: ["model.w=[0,0,0]"]
      why: "the simpler model without Table 1's Coulomb friction"
    - id: kp_x10
      overrides: ["controller.K_P=[1000,1000,1]"]
      why: "a proportional gain ten times ours"
- id: fig5_negative_x_larger
  figure: fig5
  experiments: [fig5]
  kind: reproduction
  statement: "the negative x-coordinate has a larger amplitude (error) than the positive"
  metric: error_ratio_negative_positive_x
  args: {experiment: fig5, t_min: 2.0}
  paper: "> 1"
  unit: "-"
  tolerance: {range: [1.0, null]}
  source: sec. 5.4
  note: >-
    not a numerics question here: it passes (1.73) with Table 1's w read as N mm torques (assumption
    friction_units), and also under both controls (K_P x 10: 1.03, no friction: 1.52)
  controls:
    - id: kp_x10
      overrides: ["controller.K_P=[1000,1000,1]"]
      why: "a proportional gain ten times ours"
    - id: frictionless
      overrides: ["model.w=[0,0,0]"]
      why: "the simpler model without Table 1's Coulomb friction"
- id: fig5_input_peak
  figure: fig5
  experiments: [fig5]
  kind: reproduction
  statement: "large fluctuating torques are needed (input axis -40 .. 40 N m)"
  metric: max_abs_each
  args: {experiment: fig5, signals: [u1, u2]}
  paper: 40.0
  unit: N m
  tolerance: {range: [4.0, 40.0]}
  source: sec. 5.4, fig. 5 (input panel)
  note: >-
    the printed axis bounds the peak input to an order of magnitude: [4, 40] N m. Ours about 1 N m, as
    in fig3: our RK run has no bursts (fig6's axis is +-50 N m likewise)
  controls:
    - id: frictionless
      overrides: ["model.w=[0,0,0]"]
      why: "the simpler model without Table 1's Coulomb friction"
    - id: continuous_controller
      overrides: [integrator.hold=false]
      why: "RK with the input recomputed at every stage (no zero-order hold)"
- id: fig5_torque_bursts_quadrant
  figure: fig5
  experiments: [fig5]
  kind: reproduction
  statement: "large fluctuating torques are needed if x is positive and y negative"
  metric: input_fluctuation_quadrant_ratio
  args: {experiment: fig5, t_min: 2.0}
  paper: "> 1"
  unit: "-"
  tolerance: {range: [2.0, null]}
  source: secs. 5.4, 5.5
  note: >-
    the largest sample-to-sample jump of the inputs in x > 0, y < 0 over that elsewhere; "large" read as
    at least twice. Ours below 1: no bursts anywhere
  controls:
    - id: frictionless
      overrides: ["model.w=[0,0,0]"]
      why: "the simpler model without Table 1's Coulomb friction"
    - id: continuous_controller
      overrides: [integrator.hold=false]
      why: "RK with the input recomputed at every stage (no zero-order hold)"

# ---------------------------------------------------------------------------------------------- fig6
- id: fig6_like_fig4
  figure: fig6
  experiments: [fig6, fig4]
  kind: check
  statement: "the realised trajectory is practically identical to the one of the second experiment"
  metric: rms_difference
  args: {a: fig6, b: fig4, signals: [x, y]}
  paper: 0.0
  unit: m
  tolerance: {abs: 0.005}
  source: sec. 5.5
  note: >-
    check: a numerics agreement (Euler and adaptive RK on the same sampled loop); no reading of the
    mechanism separates them, since every override applies to both runs alike
- id: fig6_passes_point_time
  figure: fig6
  experiments: [fig6]
  kind: check
  statement: "after 2.5 seconds the point (x, y) = (0, 0.1) is passed"
  metric: closest_approach_time
  args: {experiment: fig6, point: [0.0, 0.1], t_min: 2.0, t_max: 3.0}
  paper: 2.5
  unit: s
  tolerance: {abs: 0.25}
  source: sec. 5.5
  note: "check: the desired circle is at (0, 0.1) at 2.5 s by our choice of its phase (see fig4_passes_point_time)"
- id: fig6_error_increases
  figure: fig6
  experiments: [fig6]
  kind: reproduction
  statement: >-
    (0, 0.1) is passed after 2.5 s with a velocity near the desired one; surprisingly the controller is not
    able to keep the tracking error that small: it increases rapidly
  metric: decay_ratio
  args: {experiment: fig6, signals: [e_x, e_y], early: [2.4, 2.6], late: [2.6, 5.0]}
  paper: "> 1"
  unit: "-"
  tolerance: {range: [2.0, null]}
  source: sec. 5.5
  note: >-
    max error over 2.6-5 s over that at the passage (2.4-2.6 s); "increases rapidly" read as at least
    doubling within a period and a quarter. Ours about 1: the error keeps decaying
  controls:
    - id: frictionless
      overrides: ["model.w=[0,0,0]"]
      why: "the simpler model without Table 1's Coulomb friction"
    - id: continuous_controller
      overrides: [integrator.hold=false]
      why: "RK with the input recomputed at every stage (no zero-order hold)"

# ------------------------------------------------------------------------------------------- floquet
- id: floquet_edge_of_stability
  figure: floquet
  experiments: [floquet]
  kind: check
  statement: "the reference equation (9) is on the edge of stability: |multipliers| = 1"
  metric: floquet_max_modulus_deviation
  args: {experiment: floquet}
  paper: 0.0
  unit: "-"
  tolerance: {abs: 1.0e-6}
  source: sec. 7
  note: >-
    check: the linearisation without friction (as the paper's eq. 12 is printed) derives from a
    Lagrangian without dissipation, so det Phi(T) = 1 by construction and |mu| = 1 whenever the pair is
    complex; it fails only inside a parametric-resonance tongue. The equation that is simulated keeps the
    smoothed friction: floquet_simulated_edge_of_stability
- id: floquet_simulated_edge_of_stability
  figure: floquet_simulated
  experiments: [floquet_simulated]
  kind: reproduction
  statement: >-
    "the eigenvalues of Phi(T) are both equal to one. This implies that the reference equation (9) is on
    the edge of stability" (App. C classifies by the modulus: |lambda| = 1 stable, < 1 asymptotically)
  metric: floquet_max_modulus_deviation
  args: {experiment: floquet_simulated}
  paper: 0.0
  unit: "-"
  tolerance: {abs: 0.05}
  source: sec. 7, App. C
  note: >-
    the modulus reading, on the equation that is simulated (eq. 21 with the tanh-smoothed friction,
    linearised about rho = 0): the left slide's friction w3 tanh(x_L'/v_s) damps rho with
    c_f = (w3/v_s) sech^2(x'/v_s) near every reversal of x', so det Phi(T) = 1.3e-8 (Liouville) and the map
    contracts: the multipliers are inside the unit circle. Tolerance 0.05 as for the literal reading
  controls:
    - id: frictionless
      overrides: ["model.w=[0,0,0]"]
      why: >-
        positive control: the equation without friction (the paper's eq. 12) is conservative and on the
        edge (|mu| = 1), so the metric can pass; a failure here is the friction's
    - id: torsional_stiffness
      overrides: [model.k=4600]
      why: "k = 0.46 N m/rad read as a torsion spring (4600 N/m at the rims): a stiffer spindle"
- id: floquet_multipliers_equal_one
  figure: floquet_simulated
  experiments: [floquet_simulated]
  kind: reproduction
  statement: "after one period (T = 2 s) the eigenvalues of Phi(T) are both equal to one"
  metric: floquet_max_distance_from_one
  args: {experiment: floquet_simulated}
  paper: 0.0
  unit: "-"
  tolerance: {abs: 0.05}
  source: sec. 7
  note: >-
    read literally (mu = 1; the modulus reading is floquet_simulated_edge_of_stability), on the equation
    that is simulated (with the smoothed friction). Was, in the first pass, on the frictionless
    linearisation, where it fails too (max |mu - 1| = 0.865 with the rigid transverse; NOTES.md sec. 5)
  controls:
    - id: frictionless_spindle_free
      overrides: ["model.w=[0,0,0]", model.k=0, model.kinematics=sheared]
      why: >-
        positive control: the sheared transverse with neither friction nor spring, where the equation is
        a free particle in mu rho and both multipliers are 1 (NOTES.md sec. 5): the metric can pass
    - id: torsional_stiffness
      overrides: [model.k=4600]
      why: "k = 0.46 N m/rad read as a torsion spring (4600 N/m at the rims)"

# ---------------------------------------------------------------------------------------------- fig7
- id: fig7_error_small
  figure: fig7
  experiments: [fig7]
  kind: reproduction
  statement: >-
    errors are small (axis x 10^-3 m, up to about 6), but during 20 s it could not be shown that they
    decrease to zero
  metric: max_abs
  args: {experiment: fig7, signals: [e_x, e_y], t_min: 15.0}
  paper: 0.006
  unit: m
  tolerance: {range: [0.0006, 0.006]}
  source: sec. 8.4, fig. 7
  note: >-
    size and persistence in one claim (was fig7_error_small over 0-20 s, one-sided, and
    fig7_error_not_decaying, a ratio): the max over the last 5 s of the 20 s run, inside the printed
    axis to an order of magnitude below it
  controls:
    - id: continuous_controller
      overrides: [integrator.hold=false]
      why: "RK with the input recomputed at every stage (the continuous loop of sec. 4)"
    - id: online_reference
      overrides: [controller.reference=online]
      why: "the on-line reference equation of sec. 5 instead of the off-line periodic reference"
- id: fig7_residual_nonzero
  figure: fig7
  experiments: [fig7]
  kind: reproduction
  statement: "with the off-line periodic reference the right-hand side of the error equation (24) is not zero"
  metric: max_abs
  args: {experiment: fig7, signals: [residual]}
  paper: "> 0"
  unit: N m
  tolerance: {range: [1.0e-3, null]}
  source: sec. 8.7
  note: >-
    the paper prints no size; 1e-3 N m is our threshold, 0.5 % of the smallest torque in the unactuated
    row that Table 1 gives (r w3 = 0.2 N m). With our nonlinear periodic orbit the residual comes from
    the sampling (it vanishes with a continuous controller); with the paper's linear BVP it is structural
  controls:
    - id: continuous_controller
      overrides: [integrator.hold=false]
      why: "RK with the input recomputed at every stage (the continuous loop of sec. 4)"
    - id: online_reference
      overrides: [controller.reference=online]
      why: "the on-line reference equation of sec. 5 (then eq. 9 holds and the residual is zero)"

- id: fig7_projected_residual_nonzero
  figure: fig7_projected
  experiments: [fig7_projected]
  kind: reproduction
  statement: >-
    with the control law (8) and the off-line reference (eq. 25) "the right-hand side of equation (26) in
    general will not equal zero"
  metric: max_abs
  args: {experiment: fig7_projected, signals: [residual]}
  paper: "> 0"
  unit: N m
  tolerance: {range: [1.0e-3, null]}
  source: sec. 8.7, eqs. (25)-(26)
  note: >-
    the residual logged is A33 (rho_d'' - rho''), rho'' from the unactuated row (9): (26)'s right-hand side
    is M* N times this difference over A33. Threshold as fig7_residual_nonzero (0.5 % of r w3), written
    before the run
  controls:
    - id: continuous_controller
      overrides: [integrator.hold=false]
      why: "RK with the input recomputed at every stage (the continuous loop of sec. 4)"
    - id: online_reference
      overrides: [controller.reference=online]
      why: "the on-line reference equation of sec. 5 (rho_r'' from eq. 9 itself: nothing to differ)"

# ---------------------------------------------------------------------------------------------- fig8
- id: fig8_error_not_decaying
  figure: fig8
  experiments: [fig8]
  kind: reproduction
  statement: "the initial tracking error does not decrease"
  metric: decay_ratio
  args: {experiment: fig8, signals: [e_x, e_y], early: [0.0, 5.0], late: [35.0, 40.0]}
  paper: ">= 1"
  unit: "-"
  tolerance: {range: [0.5, null]}
  source: sec. 8.5
  note: "with the periodic orbit of eq. (21) our error decays; it depends on the periodic solver (NOTES.md)"
  controls:
    - id: continuous_controller
      overrides: [integrator=rk45, integrator.hold=false]
      why: "the continuous-time loop of sec. 4 (no 100 Hz sampling)"
    - id: online_reference
      overrides: [controller.reference=online]
      why: "the on-line reference equation of sec. 5 instead of the off-line periodic reference"
- id: fig8_x_drifts
  figure: fig8
  experiments: [fig8]
  kind: reproduction
  statement: "x increases drastically (axis up to several metres over 40 s)"
  metric: max_abs
  args: {experiment: fig8, signals: [x]}
  paper: "several"
  unit: m
  tolerance: {range: [1.0, 4.0]}
  source: sec. 8.5, fig. 8
  note: >-
    "several metres" (lower bound, as before) and the printed x axis, which ends at 4 m (upper bound, new).
    Ours 0.15 m; within 0.35 m under every declared alternative (0.35 with the linear BVP)
  controls:
    - id: continuous_controller
      overrides: [integrator=rk45, integrator.hold=false]
      why: "the continuous-time loop of sec. 4 (no 100 Hz sampling)"
    - id: online_reference
      overrides: [controller.reference=online]
      why: "the on-line reference equation of sec. 5 instead of the off-line periodic reference"
- id: fig8_y_tracked
  figure: fig8
  experiments: [fig8]
  kind: reproduction
  statement: "again, the y-coordinate is tracked well"
  metric: error_ratio
  args: {experiment: fig8, numerator: [e_y], denominator: [e_x], t_min: 5.0}
  paper: 0.0
  unit: "-"
  tolerance: {range: [0.0, 0.2]}
  source: sec. 8.5
  note: "0.2 is our reading of 'tracked well' next to x's drift, as in fig4_y_over_x_error"
  controls:
    - id: frictionless
      overrides: ["model.w=[0,0,0]"]
      why: "the simpler model without Table 1's Coulomb friction"
    - id: online_reference
      overrides: [controller.reference=online]
      why: "the on-line reference equation of sec. 5 instead of the off-line periodic reference"
- id: fig8_deformation_small
  figure: fig8
  experiments: [fig8]
  kind: reproduction
  statement: "the deformation remains small, but a consequence of this is that x increases drastically"
  metric: max_abs
  args: {experiment: fig8, signals: [theta]}
  paper: "small"
  unit: rad
  tolerance: {range: [0.0, 0.1]}
  source: sec. 8.5
  note: >-
    theta, the transverse's rotation, atan of the paper's flexible coordinate (r/d)(phi1 - phi3); "small"
    read as within 0.1 rad, where tan(theta) = theta to 0.3 % (the small-deformation assumption of sec. 6)
  controls:
    - id: frictionless
      overrides: ["model.w=[0,0,0]"]
      why: "the simpler model without Table 1's Coulomb friction"
    - id: online_reference
      overrides: [controller.reference=online]
      why: "the on-line reference equation of sec. 5 instead of the off-line periodic reference"

# ------------------------------------------------------------------------------------------ sec. 9.1
- id: conclusion_deformation_large
  figure: fig7
  experiments: [fig7]
  kind: reproduction
  statement: >-
    (with the off-line reference) "with systems without an initial tracking error, performance seems to
    be acceptable, but the deformation is large"
  metric: max_abs
  args: {experiment: fig7, signals: [theta]}
  paper: "large"
  unit: rad
  tolerance: {range: [0.1, null]}
  source: sec. 9.1 (fig. 7's run, sec. 8.4)
  note: >-
    "large" read as beyond the small-deformation range of fig8_deformation_small (0.1 rad), the
    threshold of that claim; added after the sensitivity run (it is the conclusion's counterpart of
    fig8's "remains small", and the two discriminate between the stiffness readings). NOTES sec. 3 cited
    fig3's large deformation in support of the rim reading of k, so that reading is not independent of it
  controls:
    - id: stiff_spindle
      overrides: [model.k=4600]
      why: "a stiff spindle (k = 0.46 N m/rad read as a torsion spring): the simpler, nearly rigid model"
    - id: continuous_controller
      overrides: [integrator.hold=false]
      why: "RK with the input recomputed at every stage (the continuous loop of sec. 4)"
