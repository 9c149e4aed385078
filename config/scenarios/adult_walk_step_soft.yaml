# adult_walk_step on the soft ground (§6.3: sim.contact.soft from the start): S9's first step on
# the soft ground for the integration tests (overlays as adult_walk_step's).
name: adult_walk_step_soft
duration_s: 0.45
events:
  - {t: 0.0, ground: {model: soft}}
