# Open-loop gait (issue 4): an omnidirectional mix, 60 s of walking in 10 s segments.
name: walk_omni
duration_s: 66
events:
  - {t: 2.0, walk: {vx_m_s: 0.10, vy_m_s: 0.0, wz_rad_s: 0.0}}
  - {t: 12.0, walk: {vx_m_s: 0.08, vy_m_s: 0.04, wz_rad_s: 0.0}}
  - {t: 22.0, walk: {vx_m_s: 0.05, vy_m_s: 0.0, wz_rad_s: 0.15}}
  - {t: 32.0, walk: {vx_m_s: -0.06, vy_m_s: -0.04, wz_rad_s: 0.0}}
  - {t: 42.0, walk: {vx_m_s: 0.0, vy_m_s: 0.04, wz_rad_s: -0.15}}
  - {t: 52.0, walk: {vx_m_s: 0.12, vy_m_s: 0.0, wz_rad_s: -0.1}}
  - {t: 62.0, stop: {}}
