# The full process group in simulation, lockstep (deterministic, faster than real time).
# Built-in variables: ${BIN} (build/bin), ${ROOT} (source tree), ${RUNDIR} (run folder), ${SCENARIO}.
group: sim
env:
  LCM_DEFAULT_URL: "udpm://239.255.76.67:7667?ttl=0"
vars:
  CONFIG: "${ROOT}/config/processes.yaml"
  ROBOT: "${ROOT}/config/robots/kid"
  CLOCK: sim
  SCENARIO: "${ROOT}/config/scenarios/stand.yaml"
  CONFIG_OVERLAY: ""   # FILE[:FILE...] merged over CONFIG, e.g. ${ROOT}/config/overlays/closed-loop.yaml
  REALTIME: ""         # --realtime: every process SCHED_FIFO + mlockall (tools/bench/run-bench.sh)
  # --no-channel-filter: every process receives every channel's datagrams (the kernel channel
  # filter, processes/common channel_filter.hpp, is on by default; the bench measures both)
  CHANNEL_FILTER: ""
  COMMON: "--config ${CONFIG} --config-overlay '${CONFIG_OVERLAY}' --robot ${ROBOT} --clock ${CLOCK} --run-dir ${RUNDIR} ${REALTIME} ${CHANNEL_FILTER}"
# Lockstep waits for every process but not for lcm-logger, which drops datagrams when it falls 30
# messages behind: as root it runs SCHED_FIFO (it blocks on its socket, so it only preempts the
# busy processes when a message is there), else at niceness -10, so that they do not starve it.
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
