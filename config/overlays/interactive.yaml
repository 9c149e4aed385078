# Overlay for an operator at the wheel (`tools/stride launch sim --interactive` adds it, with
# config/scenarios/interactive.yaml): the lockstep simulation runs at most at wall-clock pace, so
# `tools/stride teleop --vx 0.1 --duration 3` walks the robot for 3 s of its time (slower, never
# faster, when the machine cannot keep up; lockstep keeps the control loops exact under load).
sim:
  lockstep:
    max_real_time_factor: 1.0
