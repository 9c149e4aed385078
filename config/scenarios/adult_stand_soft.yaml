# The adult biped stands 5 s on the soft ground (steering paper §6.3; stiffness and damping per
# contact point: sim.contact.soft in config/processes.yaml).
name: adult_stand_soft
duration_s: 5
events:
  - {t: 0.0, ground: {model: soft}}
