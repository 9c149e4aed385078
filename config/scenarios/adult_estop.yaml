# The adult biped stands 2 s on the PD + gravity hold, then an e-stop puts servo_driver in its
# safe state, the drives' damping mode: the robot sinks and tips slowly (about 7 cm and 0.25 rad in
# 1.5 s) instead of falling limp (a zero-torque robot drops 0.46 m in 0.4 s, AdultWorld.Damping...).
# The damping is no balance controller: left in it, the robot tips over backward after ~2.5 s.
name: adult_estop
duration_s: 3.5
events:
  - {t: 2.0, estop: {stop: true}}
