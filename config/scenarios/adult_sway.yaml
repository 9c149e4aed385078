# The adult biped stands on the PD + gravity hold and is pushed forward, sideways and backward
# (it sways on its joint stiffness, the feet stay flat): moving input for the estimator's
# stance-foot frame and theta against SIM_TRUTH.
name: adult_sway
duration_s: 4
events:
  - {t: 1.0, push: {link: trunk, force_n: [25, 0, 0], point_m: [0, 0, 0.2], duration_s: 0.2}}
  - {t: 2.0, push: {link: trunk, force_n: [0, 20, 0], point_m: [0, 0, 0.2], duration_s: 0.2}}
  - {t: 3.0, push: {link: trunk, force_n: [-25, 0, 0], point_m: [0, 0, 0.2], duration_s: 0.2}}
