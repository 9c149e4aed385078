# The first step of adult_walk (0.45 s: the start on the reference, its single support, the first
# touchdown at ~0.42 s), for the integration tests (tests/integration/test_adult.cpp). Overlays as
# adult_walk's; with adult_s9_start.yaml instead of adult_walk_start.yaml: S9's first step.
name: adult_walk_step
duration_s: 0.45
events: []
