# fat2010 sec. 2.B: FAT-based adaptive controller (eqs. 14, 16, 20, 25). Only Lambda, K_d and n_terms are
# printed; the rest is chosen (papers/fat2010/NOTES.md, "Gains", sec. 2b and "Sensitivity"). The printed
# K_d = diag(0.1, 0.1) with tau_d', tau_d'' from a differentiator of tau_d (sec. 2b); the first delivery's
# K_d = diag(5, 5) with the D^-inversion rates is the alternative `K_d/run_of_record_kd5_estimated`.
defaults:
  - /schema/controller/fat@_here_
  - _self_
_target_: repro.controllers.fat.FATAdaptive
Lambda: [5.0, 5.0]   # [1/s] (sec. 3)
K_d: [0.1, 0.1]      # [N m s/rad] (sec. 3, printed; below the chapter's own K_d > I/4, NOTES.md sec. 2c)
omega_r: 150.0       # [rad/s] reference model J_r = I, B_r = 2 zeta omega I, K_r = omega^2 I (chosen)
zeta_r: 1.0          # [-]
n_terms: 41          # Fourier terms per element (sec. 3); any odd number
period: 100.0        # [s] base period of the Fourier basis (chosen: 10 x the run, NOTES.md sec. 5)
gamma_D: 0.1         # Q_D^-1 (chosen)
gamma_C: 0.1         # Q_C^-1
gamma_g: 2000.0      # Q_g^-1 (the rule of NOTES.md sec. 2b: largest of {500, 1000, 2000, 4000} that runs inside fig. 3's axes)
gamma_h: 1.0e-4      # Q_h^-1 (b = B_p^T P e_m is ~1e4 times larger than s)
sigma: 0.001         # sigma-modification (Remark 1)
q_m: 1.0             # Q_m = q_m I in A_m^T P + P A_m = -Q_m
D0: [0.5, 0.1]       # [kg m^2] initial diagonal of D^ (a rough guess; all other initial weights zero)
elbow: 1
reference_model: full                # (7) with tau_dd = tau_d + K_r^-1 (B_r tau_d' + J_r tau_d''); "reduced" drops them
derivative_source: differentiator    # tau_d', tau_d'' by a differentiator of tau_d (realisable, sec. 2b);
                                     # "estimated": q'', q''' by inverting D^ (realisable); "plant": oracle
differentiator_bandwidth: 600.0      # [rad/s] w_f = 4 omega_r (NOTES.md sec. 2b)
