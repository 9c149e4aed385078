# The demo course (tools/stride demo): stand, walk forward, turn, sideways, stop.
name: demo
duration_s: 40
events:
  - {t: 3.0, walk: {vx_m_s: 0.15, vy_m_s: 0.0, wz_rad_s: 0.0}}
  - {t: 13.0, walk: {vx_m_s: 0.0, vy_m_s: 0.0, wz_rad_s: 0.2}}
  - {t: 20.0, walk: {vx_m_s: 0.0, vy_m_s: 0.05, wz_rad_s: 0.0}}
  - {t: 28.0, walk: {vx_m_s: 0.0, vy_m_s: -0.05, wz_rad_s: 0.0}}
  - {t: 35.0, stop: {}}
