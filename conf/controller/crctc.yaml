# Direct CRCTC in end-effector coordinates (Veldpaus 1996, sec. 4). The report lost the gains: the values
# below are chosen, not read (papers/veldpaus1996/NOTES.md, "Gains").
defaults:
  - /schema/controller/crctc@_here_
  - _self_
_target_: repro.controllers.crctc.DirectCRCTC
Lambda: [5.0, 5.0]          # [1/s] on x, y
K_D: [20.0, 20.0, 1.0]      # [N s/m, N s/m, N m s] on x, y, rho (the flexible coordinate, dimensionless)
K_P: [100.0, 100.0, 1.0]    # [N/m, N/m, N m] on x, y, rho
reference: online           # online: eq. (9) integrated with the plant; periodic: sec. 8.2 off-line
periodic_solver: nonlinear  # periodic reference: nonlinear eq. (21) by shooting, or linear eqs. (15)-(17)
periodic_law: least_squares  # periodic reference: eq. (23) least squares, or 'projected': eq. (25), sec. 8.7
