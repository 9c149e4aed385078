# A group of dummy processes to try stride-launch without the robot stack:
#   build/bin/stride-launch run tools/launcher/examples/dummy.yaml --duration 10
#   build/bin/stride-launch status        (second terminal)
#   build/bin/stride-launch restart worker
group: dummy
vars:
  PERIOD: "0.5"
logger: {enabled: true, channels: ".*"}
processes:
  - name: ticker
    exec: "bash -c 'while true; do echo tick; sleep ${PERIOD}; done'"
    stop_signal: SIGTERM
    stop_timeout_s: 1
  - name: worker
    exec: "sleep 3600"
    respawn: true
    depends_on: [ticker]
    start_delay_s: 0.2
