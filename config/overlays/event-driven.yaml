# The event-driven real-time chain (issue 17), for the wall clock (config/groups/sim-realtime.yaml;
# lockstep keeps every loop on its grid): the estimator ticks on each IMU sample, walking control
# computes on the newest estimate at its own rate, the servo driver forwards a new JOINT_CMD at
# once. rate_hz stays each loop's fallback (a period without a trigger ticks all the same).
# tick_on: stride::node::TickParams (processes/common/include/stride/node/tick_trigger.hpp). With
# the adult's 1 kHz controller (adult.yaml) add walking_control: {tick_on: EST_STATE}.
state_estimator:
  tick_on: IMU
servo_driver:
  tick_on: JOINT_CMD
