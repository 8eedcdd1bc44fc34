# @package _global_
# Tenbult (1993), Adaptive CTCRC of a flexible RT-manipulator. Brief: ../shared/papers/tenbult1993.md.
# Settings per figure caption (ch. 3); every value the scan lost is read in papers/tenbult1993/NOTES.md.
# Integrators (NOTES.md, "Integrator"): continuous control (the theoretical case) with the adaptive
# Dormand-Prince pair over the whole span (hold=false), rtol the caption's "tol." (1e-4 or 1e-3),
# atol 1e-6, reporting every 20 ms; for the composite adaptation (figs 8-10) the same with LSODA
# (integrator.method=LSODA: the motor row of the estimation model is stiff); the
# discrete-time figures (14-16) a sampled controller with a zero-order hold at dt = 0.01 s and RK4 with
# the same step for the plant.
defaults:
  - /model: rt_robot
  - /controller: ctcrc
  - /integrator: rk45
  - /trajectory: sinusoid

sim:
  duration: 20.0

paper:
  key: tenbult1993
  title: Adaptive CTCRC of a flexible RT-manipulator
  citation: >-
    Tenbult, E. (1993). Adaptive Computed Torque Computed Reference Control of a flexible
    RT-manipulator: theoretical analysis, simulations and experiments. WFW report 93.178, Eindhoven
    University of Technology.
  # Every alternative below is also run 10,000x tighter (the integration_tolerance/tight overrides): the runs
  # of record keep the caption's "tol.", at which some cells of the matrix are decided by the integration's
  # error (NOTES.md, "The integration tolerance declared"); such a cell is marked and not counted as a flip.
  integration_check: integration_tolerance/tight
  # Unprinted or ambiguous inputs (DESIGN.md, "Assumptions"; issue 14). Each alternative is a set of
  # overrides applied on top of every experiment; NOTES.md ("Controls, kinds and assumptions") lists which
  # claims flip under which alternative.
  assumptions:
    trajectory:
      text: >-
        sec. 3.1: "The desired trajectory itself must be chosen smooth enough not to excite high frequency
        dynamics. The desired trajectory for simulation purpose is: (3.3)"; the equation is lost in the
        scan. Ch. 4 (4.2) uses q_sd = A_t sin(w_t t), q_ed = A_r sin(w_r t) with A_t = 0.1, A_r = 0.2,
        w_t = 0.5, w_r = 0.1 on the hardware.
      reading: "q_sd = 1 + 0.5 sin(0.7 t) [m], q_ed = 0.5 sin(0.7 t) [rad] (conf/trajectory/sinusoid.yaml)"
      why: >-
        Chosen by criteria written (and committed) before the search and before any claim was read
        (issue 16; repro/papers/tenbult1993/trajectory_criteria.py, NOTES.md "Desired trajectory"): e_r from
        t = 0 within the printed +-0.5 of figs. 4, 6, 8, 12; |F|, |M| within the +-100 of figs. 8, 12, 14;
        the saturated fig. 16 run's estimates within its -20..40 axis; the normalised information matrix
        of p1..p3 on the desired motion with smallest eigenvalue >= 0.01 (q_s excursion enough to tell p1,
        p2, p3 apart). Searched over A_s in {0.1, 0.25, 0.5} m, A_e in {0.25, 0.5, 1} rad, w in {0.5,
        0.7, 1} rad/s (q_s and q_e alike) and the ch. 4 form; three candidates met every criterion (this
        one, A_e = 1 at w = 0.7, and the ch. 4 form), and the stated tie-break (the stronger excitation:
        0.067 against 0.036 and 0.056) took this one. The first pass's
        w = 1, A_e = 1 (fitted to fig. 4's error axis) violates 7 of the 10 criteria.
      alternatives:
        first_pass: [trajectory.A_s=0.5, trajectory.w_s=1.0, trajectory.A_e=1.0, trajectory.w_e=1.0]
        runner_up: [trajectory.A_s=0.5, trajectory.w_s=0.7, trajectory.A_e=1.0, trajectory.w_e=0.7]
        half_amplitude_w1: [trajectory.A_s=0.25, trajectory.w_s=1.0, trajectory.A_e=0.5, trajectory.w_e=1.0]
        w2: [trajectory.A_s=0.5, trajectory.w_s=2.0, trajectory.A_e=1.0, trajectory.w_e=2.0]
        ch4_form: [trajectory.A_s=0.1, trajectory.w_s=0.5, trajectory.A_e=0.2, trajectory.w_e=0.1]
    run_length:
      text: >-
        fig. 4 (and 6, 8, 14, 16): the time axes of the e_r and u panels read "0 15 10 115 20" (0-20 s),
        those of the tracking-error and estimate panels "0 150" (0-50 s with a stray "1", or 0-15-0).
        Figs. 5, 7, 9, 11, 13 print "40 50" and are run for 50 s.
      reading: "50 s for figs. 4, 6, 8, 14, 16 (and fig. 16's noise-only and saturation-only splits), whose e_r and u panels are drawn over 0-20 s; 20 s for figs. 1, 3, 12, 15, 17; 50 s for the large-initial-error runs"
      why: >-
        Read from all panels of each figure together (issue 16): the stray "1" of "0 15 10 115 20" (0 5 10
        15 20) is the OCR's, so "0 150" is 0 50, and fig. 16's tracking-error panel prints a clean "0 50".
        The e_r and u panels end at 20 s; the tracking-error and estimate panels at 50 s. The 20 s of the
        first pass (the readable panels taken for the whole figure) is the alternative.
      alternatives:
        # one override set for every experiment: it also cuts the 50 s large-initial-error runs to 20 s, so
        # their 40-50 s claims are not evaluated under it (a side effect, NOTES.md)
        panel_20s: [sim.duration=20.0]
    large_initial_errors:
      text: >-
        captions of figs. 5, 7, 9, 13: "e^T(0) = [4 2], e'^T(0) = [0 1]"; sec. 3.2: "e^T(0) = [SA 2A]"
        (unreadable); the sign convention of e is not visible in the captions; the motor's initial state
        is not printed.
      reading: "e = q_d - q, e(0) = [4 m, 2 rad], e'(0) = [0, 1]: q(0) = [-3, -2, -2], q'(0) = [0.5, 0, 0] (motor at q_e, spring relaxed, at rest)"
      why: >-
        Chosen from the caption as printed and fig. 7's tracking-error axis (-5 .. 10 holds an initial
        error of 4), before the claims were written (NOTES.md, "Initial conditions"). e = q_d - q is the
        brief's and (2.4)'s convention.
      alternatives:
        other_sign: ["sim.q0=[5.0,2.0,2.0]", "sim.qd0=[0.5,2.0,0.0]"]
    elastic_reference:
      text: >-
        (2.32)-(2.34) (component form of the CTCRC law): the elastic link's reference position q_er is not
        legible; the law needs q_er in the spring term k (q_er - q_ur).
      reading: "q_er = integral of q_er' from q_ed(0) (controller state), which makes V' = -e_r' K_r e_r exact"
      why: >-
        Chosen from the Lyapunov function (2.12) and its derivative (the stability proof the text gives),
        before the claims were written (NOTES.md, "Controller"); q_er = q_ed is the other reading a
        reader could take from the figures' definitions of the errors.
      alternatives:
        desired: [controller.elastic_reference=desired]
    composite_gain:
      text: >-
        sec. 3.2.2, captions of figs. 8, 9: "r=1" for the composite runs against "r=10" for the direct
        ones; the text lowers Gamma "in order to avoid numerical difficulties, which are caused by the
        extreme value of the derivative" of p^(4), and says "the smoother behaviour could be ascribed to
        the lower adaptation gain".
      reading: "Gamma = 1 for composite, 10 for direct, as printed"
      why: >-
        The printed gains. The text's reason for the lower gain is its explicit integrator, which LSODA
        does not share, so the comparison at equal gains is an equally defensible reading of "almost
        identical circumstances" (issue 16). The override is global: equal_gain_10 also raises fig. 15's
        printed Gamma = 1 to 10, equal_gain_1 lowers every direct run's Gamma to 1; only the composite
        claims' rows are about this assumption.
      alternatives:
        equal_gain_10: ["controller.Gamma=[10.0,10.0,10.0,10.0]"]
        equal_gain_1: ["controller.Gamma=[1.0,1.0,1.0,1.0]"]
    friction_regularisation:
      text: >-
        sec. 3.2.5, fig. 17: "M_f = [.5 .5 .5]", an additive disturbance "M_f sign(q')" in the plant.
      reading: "0.5 tanh(q_i'/1e-3) on each of q_s, q_e, q_u (plant.friction_velocity = 1e-3)"
      why: >-
        sign() regularised so the ODE stays Lipschitz for the adaptive integrator; the scale 1e-3 m/s,
        rad/s is small against the trajectory's velocities (0.5-1), chosen before the claims were written.
      alternatives:
        sharper: [plant.friction_velocity=1.0e-4]
    noise_sampling:
      text: >-
        sec. 3.2.5: "x_i' = x_i + V_w rand(normal)", V_w = 0.001; no sampling interval or seed is printed.
      reading: "one standard-normal sample per entry of [q, q'] every 0.01 s (the controller's sample time), seed 1"
      why: >-
        The controller of the discrete-time runs samples at 0.01 s; a new sample per controller call is
        the natural reading. Seed 1 is the first; seeds 2-5 are run beside it (fig16_seed2..5).
      alternatives:
        per_5ms: [plant.noise_dt=0.005]
    integration_tolerance:
      text: >-
        captions of figs. 1-13: "tol. = 1e-4" (1e-3 for the large initial errors of figs. 5, 7, 9, 13); the
        integrator is not named. MATLAB's ode45 of the time accepts a step when its local error estimate,
        in the infinity norm of the whole state, is at most tol max(||y||, 1): one absolute-type threshold,
        not scipy's per-component rtol and atol.
      reading: "rtol = tol., atol = 1e-6 (scipy's Dormand-Prince pair, or LSODA for the composite runs)"
      why: >-
        rtol is the caption's tol.; atol = 1e-6 keeps the small components (the errors late in a run, of
        order 1e-4) resolved. Not chosen blind: the first pass saw that atol = tol. moves fig. 5's late
        error and p^3 + p^4 (NOTES.md, "Integrator per experiment"), so the reading is declared here with
        that alternative and with a 10,000x tighter integration, which says whether the integration's
        error decides any verdict.
      alternatives:
        # atol equal to each experiment's own rtol (integrator.atol=null; the RK4 runs have no tolerance
        # and are untouched)
        atol_is_tol: [integrator.atol=null]
        tight: [integrator.rtol=1.0e-7, integrator.atol=1.0e-9]
  experiments:
    # Bases (abstract: never run themselves). Continuous control with the adaptive pair over the whole span
    # (hold=false), reporting every 20 ms, atol 1e-6; tol. 1e-4 for the runs without initial errors, 1e-3 for
    # the large initial errors with the time-varying Lambda(t) (3.5) over 50 s; the discrete-time runs hold
    # the input over dt = 0.01 s with RK4 for the plant; the composite runs use LSODA (stiff motor row).
    _continuous:
      abstract: true
      overrides: [integrator.hold=false, integrator.dt=0.02, integrator.rtol=1.0e-4, integrator.atol=1.0e-6,
                  sim.initial=desired, sim.duration=20.0]
    _large_errors:
      abstract: true
      base: _continuous
      overrides: [integrator.rtol=1.0e-3, controller.lambda_schedule=time_varying, controller.t_max=10.0,
                  "controller.Lambda_max=[20.0,20.0]", sim.initial=given, "sim.q0=[-3.0,-2.0,-2.0]",
                  "sim.qd0=[0.5,0.0,0.0]", sim.duration=50.0]
    _composite:
      abstract: true
      overrides: [controller.adaptation=composite, "controller.Gamma=[1.0,1.0,1.0,1.0]", integrator.method=LSODA]
    _discrete:
      abstract: true
      overrides: [integrator=rk4, integrator.dt=0.01, integrator.hold=true, "controller.Lambda=[20.0,20.0]",
                  sim.initial=desired, sim.duration=20.0]
    fig1:
      description: non-adaptive error system (2.9) (exact parameters), constant Lambda = 20, large initial errors, 20 s
      base: _continuous
      overrides: [controller.adaptation=none, "controller.p0=[3.0,3.0,15.0,5.0]", "controller.Lambda=[20.0,20.0]",
                  sim.initial=given, "sim.q0=[-3.0,-2.0,-2.0]", "sim.qd0=[0.5,0.0,0.0]"]
    fig3:
      description: as fig1 with the time-varying Lambda(t) (3.5), t_max = 10, Lambda_max = 20
      base: _continuous
      overrides: [controller.adaptation=none, "controller.p0=[3.0,3.0,15.0,5.0]",
                  controller.lambda_schedule=time_varying, controller.t_max=10.0, "controller.Lambda_max=[20.0,20.0]",
                  sim.initial=given, "sim.q0=[-3.0,-2.0,-2.0]", "sim.qd0=[0.5,0.0,0.0]"]
    fig4:
      description: k = 10, no initial errors, p^(0) = 0, Lambda = 40, K_r = 20, Gamma = 10, tol 1e-4, direct, 50 s (the error and estimate panels' 0-50 s; e_r and u drawn over 0-20 s)
      base: _continuous
      overrides: [sim.duration=50.0]
    fig5:
      description: k = 10, e(0) = [4, 2], e'(0) = [0, 1], Lambda(t) (3.5) t_max = 10, Lambda_max = 20, tol 1e-3, 50 s
      base: _large_errors
    fig6:
      description: k = 1e4, no initial errors, otherwise as fig4
      base: fig4
      overrides: [model.k=10000.0]
    fig7:
      description: k = 1e4, large initial errors, otherwise as fig5
      base: fig5
      overrides: [model.k=10000.0]
    fig8:
      description: composite adaptation, Gamma = 1 (= 0.1 Gamma_direct), no initial errors, Lambda = 40, K_r = 20, 50 s
      base: _continuous
      overrides: [controller.adaptation=composite, "controller.Gamma=[1.0,1.0,1.0,1.0]", integrator.method=LSODA,
                  sim.duration=50.0]
    fig9:
      description: composite adaptation, Gamma = 1, large initial errors, otherwise as fig5
      base: _large_errors
      overrides: [controller.adaptation=composite, "controller.Gamma=[1.0,1.0,1.0,1.0]", integrator.method=LSODA]
    fig12:
      description: weak differentiation a = 100, no initial errors, Lambda = 20, K_r = 20, Gamma = 10, 20 s
      base: fig12_analytical
      overrides: [controller.derivatives=weak, controller.a_weak=100.0]
    fig12_analytical:
      description: the fig12 settings with analytical derivatives (the reference of the weak-differentiation claim)
      base: _continuous
      overrides: ["controller.Lambda=[20.0,20.0]"]
    fig13:
      description: weak differentiation a = 100, large initial errors, t_max = 10, Lambda_max = 20, 50 s
      base: _large_errors
      overrides: [controller.derivatives=weak, controller.a_weak=100.0]
    fig14:
      description: discrete time, input held over dt = 0.01 (ZOH), analytical derivatives, Lambda = 20, 50 s
      base: _discrete
      overrides: [sim.duration=50.0]
    fig15:
      description: discrete time plus Lagrange O(h^2) differentiation (C.7), k = 1000, Lambda = 10, K_r = 10, Gamma = 1, dt = 0.01
      base: _discrete
      overrides: [model.k=1000.0, controller.derivatives=numerical, controller.numerical_method=lagrange,
                  "controller.Lambda=[10.0,10.0]", "controller.K_r=[10.0,10.0,10.0]", "controller.Gamma=[1.0,1.0,1.0,1.0]"]
    fig16:
      description: measurement noise V_w = 0.001 (seed 1) and saturation |F| <= 10 N, |M| <= 50 N m, Lambda = 20, ZOH at 0.01 s
      base: _discrete
      # on the first pass's trajectory (alternative trajectory/first_pass) this seed-1 run diverges at ~7.2 s
      # (NOTES.md, fig16: p^4 winds up while M saturates); on the chosen trajectory it stays bounded
      overrides: [plant.noise_std=0.001, plant.noise_seed=1, plant.noise_dt=0.01, "plant.saturation=[10.0,50.0]",
                  sim.duration=50.0]
    fig16_seed:
      description: fig16 with the noise realisation of seed {plant.noise_seed} (realisations 2-5 beside the run of record, seed 1)
      base: fig16
      expect: ok
      grid: {plant.noise_seed: [2, 3, 4, 5]}
      id: "fig16_seed{plant.noise_seed}"
    fig16_noise:
      description: fig16 with the measurement noise only (no saturation), 50 s
      base: _discrete
      overrides: [plant.noise_std=0.001, plant.noise_seed=1, plant.noise_dt=0.01, sim.duration=50.0]
    fig16_saturation:
      description: fig16 with the actuator saturation only (no noise), 50 s
      base: _discrete
      overrides: ["plant.saturation=[10.0,50.0]", sim.duration=50.0]
    fig17:
      description: Coulomb friction 0.5 sign(q') on each coordinate in the plant only, Lambda = 20, 20 s
      base: _continuous
      overrides: ["controller.Lambda=[20.0,20.0]", "plant.coulomb=[0.5,0.5,0.5]"]
    fig10_direct_gamma1:
      description: the direct law at the composite runs' Gamma = 1 (fig10 at equal gains; issue 16), no initial errors, 50 s
      base: fig4
      overrides: ["controller.Gamma=[1.0,1.0,1.0,1.0]"]
    fig10_composite_gamma10:
      description: the composite law at the direct runs' Gamma = 10 (fig10 at equal gains; issue 16), no initial errors, 50 s
      base: fig8
      overrides: ["controller.Gamma=[10.0,10.0,10.0,10.0]"]
    fig11_composite_gamma10:
      description: the composite law at Gamma = 10 with large initial errors (fig11 at equal gains; issue 16), 50 s
      base: fig9
      overrides: ["controller.Gamma=[10.0,10.0,10.0,10.0]"]
    fig11_direct_gamma1:
      description: the direct law at Gamma = 1 with large initial errors (fig11 at equal gains; issue 16), 50 s
      base: fig5
      overrides: ["controller.Gamma=[1.0,1.0,1.0,1.0]"]
    fig15_analytical:
      description: fig15's settings with the analytical q_ur', q_ur'' instead of the Lagrange O(h^2) differentiation
      base: fig15
      overrides: [controller.derivatives=analytical]
    sweep_k:
      description: the k sweep (sec. 3.2.1), k = {model.k}, otherwise as fig5 (k = 10) and fig7 (k = 1e4)
      base: fig5
      grid: {model.k: [10.0, 100.0, 1000.0, 10000.0, 100000.0]}
      id: "sweep_k{model.k}"

  # Four panels as the report draws them (tracking error, reference velocity error, inputs, estimates),
  # with the printed axis ranges where the scan kept them (NOTES.md, "Figures").
  figures:
    fig1:
      experiments: [fig1]
      title: "Fig. 1: reference velocity error and phase plot, constant Lambda = 20, large initial errors (non-adaptive)"
      panels:
        - {y: [e_rs, e_re], ylabel: "Reference velocity error [m/s, rad/s]"}
        - {y: [e_s, e_e], ylabel: "Tracking error [m, rad]"}
        - {kind: xy, x: e_s, y: ed_s, xlabel: "e_s [m]", ylabel: "e_s' [m/s]"}
        - {kind: xy, x: e_e, y: ed_e, xlabel: "e_e [rad]", ylabel: "e_e' [rad/s]"}
    fig3:
      experiments: [fig3]
      title: "Fig. 3: reference velocity error and phase plot, time-varying Lambda(t) (3.5), large initial errors"
      panels:
        - {y: [e_rs, e_re], ylabel: "Reference velocity error [m/s, rad/s]"}
        - {y: [lambda_s], ylabel: "Lambda(t) [1/s]", paper_ylim: [0.0, 20.0]}
        - {kind: xy, x: e_s, y: ed_s, xlabel: "e_s [m]", ylabel: "e_s' [m/s]"}
        - {kind: xy, x: e_e, y: ed_e, xlabel: "e_e [rad]", ylabel: "e_e' [rad/s]"}
    fig4:
      experiments: [fig4]
      title: "Fig. 4: k = 10, no initial tracking errors (direct adaptation)"
      panels:
        - {y: [e_s, e_e], ylabel: "Tracking error [m, rad]", paper_ylim: [-0.01, 0.01]}
        - {y: [e_rs, e_re, e_ru], ylabel: "Reference velocity error [m/s, rad/s]", paper_ylim: [-0.5, 0.5], xlim: [0.0, 20.0]}
        - {y: [u1, u2], ylabel: "Input F [N], M [N m]", paper_ylim: [-200.0, 200.0], xlim: [0.0, 20.0]}
        - {y: [p1_hat, p2_hat, p3_hat, p4_hat], ylabel: "Estimated parameters", paper_ylim: [-10.0, 20.0]}
    fig5:
      experiments: [fig5]
      title: "Fig. 5: k = 10, large initial tracking errors, time-varying Lambda(t)"
      panels: &panels5
        - {y: [e_s, e_e], ylabel: "Tracking error [m, rad]", paper_ylim: [-5.0, 5.0]}
        - {y: [e_rs, e_re, e_ru], ylabel: "Reference velocity error [m/s, rad/s]"}
        - {y: [u1, u2], ylabel: "Input F [N], M [N m]"}
        - {y: [p1_hat, p2_hat, p3_hat, p4_hat], ylabel: "Estimated parameters"}
    fig6:
      experiments: [fig6]
      title: "Fig. 6: k = 1e4, no initial tracking errors"
      panels:
        - {y: [e_s, e_e], ylabel: "Tracking error [m, rad]", paper_ylim: [-0.02, 0.02]}
        - {y: [e_rs, e_re, e_ru], ylabel: "Reference velocity error [m/s, rad/s]", paper_ylim: [-0.5, 0.5], xlim: [0.0, 20.0]}
        - {y: [u1, u2], ylabel: "Input F [N], M [N m]", xlim: [0.0, 20.0]}
        - {y: [p1_hat, p2_hat, p3_hat, p4_hat, p34_hat], ylabel: "Estimated parameters", paper_ylim: [-20.0, 50.0]}
    fig7:
      experiments: [fig7]
      title: "Fig. 7: k = 1e4, large initial tracking errors"
      panels:
        - {y: [e_s, e_e], ylabel: "Tracking error [m, rad]", paper_ylim: [-5.0, 10.0]}
        - {y: [e_rs, e_re, e_ru], ylabel: "Reference velocity error [m/s, rad/s]"}
        - {y: [u1, u2], ylabel: "Input F [N], M [N m]"}
        - {y: [p1_hat, p2_hat, p3_hat, p4_hat, p34_hat], ylabel: "Estimated parameters"}
    fig8:
      experiments: [fig8]
      title: "Fig. 8: composite adaptation (Gamma = 1), no initial tracking errors"
      panels:
        - {y: [e_s, e_e], ylabel: "Tracking error [m, rad]", paper_ylim: [-0.01, 0.01]}
        - {y: [e_rs, e_re, e_ru], ylabel: "Reference velocity error [m/s, rad/s]", paper_ylim: [-0.5, 0.5], xlim: [0.0, 20.0]}
        - {y: [u1, u2], ylabel: "Input F [N], M [N m]", paper_ylim: [-100.0, 100.0], xlim: [0.0, 20.0]}
        - {y: [p1_hat, p2_hat, p3_hat, p4_hat], ylabel: "Estimated parameters", paper_ylim: [-10.0, 20.0]}
    fig9:
      experiments: [fig9]
      title: "Fig. 9: composite adaptation (Gamma = 1), large initial tracking errors"
      panels: *panels5
    fig10:
      experiments: [fig4, fig8]
      kind: compare_estimates
      labels: ["direct (Gamma = 10)", "composite (Gamma = 1)"]
      title: "Fig. 10: parameter estimates, direct and composite adaptation, no initial errors (printed gains: gain-confounded)"
    fig10_equal_gains:
      experiments: [fig4, fig10_composite_gamma10, fig10_direct_gamma1, fig8]
      kind: compare_estimates
      labels: ["direct, Gamma = 10", "composite, Gamma = 10", "direct, Gamma = 1", "composite, Gamma = 1"]
      title: "Fig. 10 at equal gains: direct and composite adaptation, each at Gamma = 10 and Gamma = 1, no initial errors"
    fig11:
      experiments: [fig5, fig9]
      kind: compare_estimates
      labels: ["direct (Gamma = 10)", "composite (Gamma = 1)"]
      title: "Fig. 11: parameter estimates, direct and composite adaptation, large initial errors (printed gains: gain-confounded)"
    fig11_equal_gains:
      experiments: [fig5, fig11_composite_gamma10, fig11_direct_gamma1, fig9]
      kind: compare_estimates
      labels: ["direct, Gamma = 10", "composite, Gamma = 10", "direct, Gamma = 1", "composite, Gamma = 1"]
      title: "Fig. 11 at equal gains: direct and composite adaptation, each at Gamma = 10 and Gamma = 1, large initial errors"
    fig12:
      experiments: [fig12]
      title: "Fig. 12: weak differentiation (a = 100), no initial tracking errors, Lambda = 20"
      panels:
        - {y: [e_s, e_e], ylabel: "Tracking error [m, rad]", paper_ylim: [-0.02, 0.02]}
        - {y: [e_rs, e_re, e_ru], ylabel: "Reference velocity error [m/s, rad/s]", paper_ylim: [-0.5, 0.5]}
        - {y: [u1, u2], ylabel: "Input F [N], M [N m]", paper_ylim: [-100.0, 100.0]}
        - {y: [p1_hat, p2_hat, p3_hat, p4_hat], ylabel: "Estimated parameters", paper_ylim: [-10.0, 20.0]}
    fig13:
      experiments: [fig13]
      title: "Fig. 13: weak differentiation (a = 100), large initial tracking errors"
      panels: *panels5
    fig14:
      experiments: [fig14]
      title: "Fig. 14: discrete time (zero-order hold, dt = 0.01 s), analytical derivatives"
      panels:
        - {y: [e_s, e_e], ylabel: "Tracking error [m, rad]", paper_ylim: [-0.04, 0.04]}
        - {y: [e_rs, e_re, e_ru], ylabel: "Reference velocity error [m/s, rad/s]", xlim: [0.0, 20.0]}
        - {y: [u1, u2], ylabel: "Input F [N], M [N m]", paper_ylim: [-100.0, 100.0], xlim: [0.0, 20.0]}
        - {y: [p1_hat, p2_hat, p3_hat, p4_hat], ylabel: "Estimated parameters", paper_ylim: [-10.0, 20.0]}
    fig15:
      experiments: [fig15]
      title: "Fig. 15: discrete time and Lagrange O(h^2) differentiation (C.7), k = 1000"
      panels:
        - {y: [e_s, e_e], ylabel: "Tracking error [m, rad]", paper_ylim: [-0.1, 0.1]}
        - {y: [e_rs, e_re, e_ru], ylabel: "Reference velocity error [m/s, rad/s]", paper_ylim: [-1.0, 1.0]}
        - {y: [u1, u2], ylabel: "Input F [N], M [N m]"}
        - {y: [p1_hat, p2_hat, p3_hat, p4_hat], ylabel: "Estimated parameters", paper_ylim: [-5.0, 10.0]}
    fig16:
      experiments: [fig16]
      title: "Fig. 16: measurement noise (V_w = 0.001) and actuator saturation (|F| <= 10, |M| <= 50)"
      panels:
        - {y: [e_s, e_e], ylabel: "Tracking error [m, rad]", paper_ylim: [-0.04, 0.04]}
        - {y: [e_rs, e_re, e_ru], ylabel: "Reference velocity error [m/s, rad/s]", paper_ylim: [-2.0, 1.0], xlim: [0.0, 20.0]}
        - {y: [u1, u2], ylabel: "Input F [N], M [N m]", paper_ylim: [-50.0, 50.0], xlim: [0.0, 20.0]}
        - {y: [p1_hat, p2_hat, p3_hat, p4_hat], ylabel: "Estimated parameters", paper_ylim: [-20.0, 40.0]}
    fig16_realisations:
      experiments: [fig16, fig16_seed]
      kind: compare_estimates
      labels: ["seed 1 (fig16)", "seed 2", "seed 3", "seed 4", "seed 5"]
      ylims: [[-5.0, 45.0], [-30.0, 5.0], [0.0, 16.0], [-100.0, 300.0]]
      title: "Fig. 16 (noise realisations): estimates with noise V_w = 0.001 and saturation, seeds 1-5"
    fig16_noise:
      experiments: [fig16_noise]
      title: "Fig. 16 (split): measurement noise V_w = 0.001 only"
      panels: &panels16
        - {y: [e_s, e_e], ylabel: "Tracking error [m, rad]", paper_ylim: [-0.04, 0.04]}
        - {y: [e_rs, e_re, e_ru], ylabel: "Reference velocity error [m/s, rad/s]", paper_ylim: [-2.0, 1.0], xlim: [0.0, 20.0]}
        - {y: [u1, u2], ylabel: "Input F [N], M [N m]", paper_ylim: [-50.0, 50.0], xlim: [0.0, 20.0]}
        - {y: [p1_hat, p2_hat, p3_hat, p4_hat], ylabel: "Estimated parameters", paper_ylim: [-20.0, 40.0]}
    fig16_saturation:
      experiments: [fig16_saturation]
      title: "Fig. 16 (split): actuator saturation |F| <= 10 N, |M| <= 50 N m only"
      panels: *panels16
    fig17:
      experiments: [fig17]
      title: "Fig. 17: Coulomb friction 0.5 sign(q') in the plant, not in the controller"
      panels:
        - {y: [e_s, e_e], ylabel: "Tracking error [m, rad]", paper_ylim: [-0.02, 0.02]}
        - {y: [e_rs, e_re, e_ru], ylabel: "Reference velocity error [m/s, rad/s]", paper_ylim: [-1.0, 1.0]}
        - {y: [u1, u2], ylabel: "Input F [N], M [N m]", paper_ylim: [-100.0, 100.0]}
        - {y: [p1_hat, p2_hat, p3_hat, p4_hat], ylabel: "Estimated parameters"}
    zoom_40_50:
      experiments: [fig5, fig7, fig9, fig13]
      kind: late_zoom
      t_min: 40.0
      t_max: 50.0
      labels: ["fig. 5: k = 10, direct", "fig. 7: k = 1e4, direct", "fig. 9: composite", "fig. 13: weak differentiation a = 100"]
      title: "Figs. 5, 7, 9, 13, the 40-50 s zoom panels: tracking errors after the transient (large initial errors)"
    sweep_k:
      experiments: [sweep_k]
      kind: sweep_k
      t_min: 40.0
      title: "Sec. 3.2.1: tracking errors after the transient (t >= 40 s) and p^3 + p^4 against k (large initial errors)"
