# Steering paper S9 on the soft ground (§6.3: the compliant contact of sim.contact.soft from the
# start), same initial errors and overlays as adult_s9_rigid.
name: adult_s9_soft
duration_s: 4.1
events:
  - {t: 0.0, ground: {model: soft}}
