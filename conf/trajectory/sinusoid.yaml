# Desired link motion for the RT-robot (Tenbult 1993). Eq. (3.3) is lost; the chapter 4 form
# q_sd = offset_s + A_s sin(w_s t), q_ed = offset_e + A_e sin(w_e t) with chosen values
# (papers/tenbult1993/NOTES.md, "Desired trajectory": chosen by a search scored only by printed axes,
# repro/papers/tenbult1993/trajectory_criteria.py).
defaults:
  - /schema/trajectory/sinusoid@_here_
  - _self_
_target_: repro.trajectories.sinusoid.Sinusoid
A_s: 0.5        # [m]
w_s: 0.7        # [rad/s]
offset_s: 1.0   # [m]
A_e: 0.5        # [rad]
w_e: 0.7        # [rad/s]
offset_e: 0.0   # [rad]
