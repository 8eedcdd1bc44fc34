# Desired end-point circle of fat2010 sec. 3: radius 0.2 m centred at (0.8, 1.0) m, one turn in 10 s
# (counter-clockwise; the start point is not printed: its phase 0.228 rad is fitted to the sizes of the
# printed tau_r(0) = [-0.39, 0.72], assumption circle_start, papers/fat2010/NOTES.md sec. 1).
defaults:
  - /schema/trajectory/circle@_here_
  - _self_
_target_: repro.trajectories.circle.Circle
radius: 0.2                  # [m]
omega: 0.6283185307179586    # [rad/s] 2 pi / 10 s
center: [0.8, 1.0]           # [m]
phase: 0.228                 # [rad] (fitted to |tau_r(0)|; 0 = from (1.0, 1.0), the first delivery)
