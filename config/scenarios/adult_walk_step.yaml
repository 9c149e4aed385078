# The first step of adult_walk (0.45 s: the start, its single support, the first touchdown at
# ~0.41 s), for the S9 integration tests (tests/integration/test_adult.cpp). Overlays as
# adult_walk's with adult_s9_start.yaml (or adult_walk_start.yaml).
name: adult_walk_step
duration_s: 0.45
events: []
