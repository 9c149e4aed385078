# The full process group in simulation, real time: every process (the simulator too) runs its loop
# on the wall clock (absolute deadlines), as on the robot. For jitter and latency figures
# (tools/bench/run-bench.sh); runs are not deterministic. The event-driven chain:
# --set CONFIG_OVERLAY=${ROOT}/config/overlays/event-driven.yaml.
# Built-in variables: ${BIN} (build/bin), ${ROOT} (source tree), ${RUNDIR} (run folder), ${SCENARIO}.
group: sim-realtime
env:
  LCM_DEFAULT_URL: "udpm://239.255.76.67:7667?ttl=0"
vars:
  CONFIG: "${ROOT}/config/processes.yaml"
  ROBOT: "${ROOT}/config/robots/kid"
  CLOCK: wall
  SCENARIO: "${ROOT}/config/scenarios/stand.yaml"
  CONFIG_OVERLAY: ""   # FILE[:FILE...] merged over CONFIG, e.g. ${ROOT}/config/overlays/closed-loop.yaml
  REALTIME: ""         # --realtime: every process SCHED_FIFO + mlockall (tools/bench/run-bench.sh)
  # --no-channel-filter: every process receives every channel's datagrams (the kernel channel
  # filter, processes/common channel_filter.hpp, is on by default; the bench measures both)
  CHANNEL_FILTER: ""
  COMMON: "--config ${CONFIG} --config-overlay '${CONFIG_OVERLAY}' --robot ${ROBOT} --clock ${CLOCK} --run-dir ${RUNDIR} ${REALTIME} ${CHANNEL_FILTER}"
# lcm-logger drops datagrams once 30 are queued for it: at SCHED_OTHER under load it lost ~40 % of
# SERVO_CMD and JOINT_CMD (573 of 1000 Hz logged while the driver ticked 1000 Hz), which made the
# first-appearance latency's tail (a dropped SERVO_CMD moves the first one logged later). As root
# it runs SCHED_FIFO 5 (below the group's --realtime 40; it blocks on its socket), else nice -10.
logger: {enabled: true, channels: ".*", nice: -10, realtime_priority: 5}
processes:
  - name: sim
    exec: "${BIN}/stride-sim ${COMMON}"
    # The simulator is the robot (and, in lockstep, the clock master): a respawned one would
    # start a new world from the start pose at t = 0 under processes that remember the old one.
    # It is not respawned; its death stops the group, with a message naming it.
    respawn: false
    essential: true
    stop_signal: SIGINT
    stop_timeout_s: 3
  - name: servo_driver
    exec: "${BIN}/stride-servo-driver ${COMMON}"
    respawn: true
  - name: state_estimator
    exec: "${BIN}/stride-state-estimator ${COMMON}"
    respawn: true
  - name: step_planner
    exec: "${BIN}/stride-step-planner ${COMMON}"
    respawn: true
  - name: walking_control
    exec: "${BIN}/stride-walking-control ${COMMON}"
    respawn: true
  - name: scenario
    exec: "${BIN}/stride-scenario ${COMMON} --scenario ${SCENARIO}"
    respawn: false
    stop_group_on_exit: true      # the scenario's end is the run's end
