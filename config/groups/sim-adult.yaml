# The adult-size torque-controlled biped (config/robots/adult) in simulation, lockstep: sim,
# servo_driver (torque mode), state_estimator and walking_control (config/overlays/adult.yaml:
# controller pd_gravity, standing), no step_planner (the kid's DCM planner).
#   tools/stride launch sim-adult --set SCENARIO=$PWD/config/scenarios/adult_stand.yaml
# Built-in variables: ${BIN} (build/bin), ${ROOT} (source tree), ${RUNDIR} (run folder), ${SCENARIO}.
group: sim-adult
env:
  LCM_DEFAULT_URL: "udpm://239.255.76.67:7667?ttl=0"
vars:
  CONFIG: "${ROOT}/config/processes.yaml"
  ROBOT: "${ROOT}/config/robots/adult"
  CLOCK: sim
  SCENARIO: "${ROOT}/config/scenarios/adult_stand.yaml"
  ADULT_OVERLAY: "${ROOT}/config/overlays/adult.yaml"
  CONFIG_OVERLAY: ""   # FILE[:FILE...] merged over CONFIG after the adult overlay
  COMMON: "--config ${CONFIG} --config-overlay '${ADULT_OVERLAY}:${CONFIG_OVERLAY}' --robot ${ROBOT} --clock ${CLOCK} --run-dir ${RUNDIR}"
logger: {enabled: true, channels: ".*", nice: -10, realtime_priority: 5}
processes:
  - name: sim
    exec: "${BIN}/stride-sim ${COMMON}"
    respawn: false
    stop_signal: SIGINT
    stop_timeout_s: 3
  - name: servo_driver
    exec: "${BIN}/stride-servo-driver ${COMMON}"
    respawn: true
  - name: state_estimator
    exec: "${BIN}/stride-state-estimator ${COMMON}"
    respawn: true
  - name: walking_control
    exec: "${BIN}/stride-walking-control ${COMMON}"
    respawn: true
  - name: scenario
    exec: "${BIN}/stride-scenario ${COMMON} --scenario ${SCENARIO}"
    respawn: false
    stop_group_on_exit: true      # the scenario's end is the run's end
