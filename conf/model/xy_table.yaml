# The flexible XY-table of Veldpaus (1996), Table 1 (van de Molengraft's estimates).
# Units as read in papers/veldpaus1996/NOTES.md: k and w are rim quantities (N/m, N).
defaults:
  - /schema/model/xy_table@_here_
  - _self_
_target_: repro.models.xy_table.XYTable
m_s: 2.3        # [kg] each slide
m_t: 8.5        # [kg] transverse
m_e: 2.3        # [kg] end-effector
l: 1.25         # [m] length of the transverse
d: 1.00         # [m] distance between the slideways
r: 0.01         # [m] belt-wheel radius
J1: 0.0022      # [kg m^2] motor 1 + belt wheel
J2: 0.000158    # [kg m^2] motor 2 + belt wheel
k: 460.0        # [N/m] spindle stiffness at the rims: "k = 0.46 [N/m]" read as 0.46 N/mm (NOTES.md sec. 3)
w: [30.0, 9.0, 20.0]        # [N] Coulomb friction forces at the rims (printed "w1 = 30 [Nm]", ...)
friction_smoothing: 0.05    # [m/s] tanh regularisation of sign(v) (NOTES.md: why)
kinematics: rigid           # rigid transverse (NOTES.md sec. 1); 'sheared' = y = r phi2, first order
com_ratio: 1.0             # [-] App. D's lambda: transverse's centre of mass lambda d/2 from the left end
