# Interactive: the robot stands and waits for an operator, with no end time. Drive it from a
# second terminal with `tools/stride teleop` (keyboard, or --vx/--vy/--wz --duration S), push it
# with `tools/stride push --force-n FX,FY,FZ`, stop the run with `tools/stride stop` (or Ctrl-C).
# Start it with `tools/stride launch sim --interactive` (README: "Driving the robot").
name: interactive
duration_s: 0        # no end
walk_cmd: false      # the operator's teleop sends WALK_CMD, not the scenario
events: []
