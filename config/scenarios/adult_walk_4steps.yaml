# The first four steps of adult_walk (1.6 s: the start on the reference, four single supports,
# three touchdowns at ~0.43, 0.83, 1.24 s), for AdultWalk.ProposedLawWalksFourTrackedSteps...
# (tests/integration/test_adult.cpp). Overlays as adult_walk's.
name: adult_walk_4steps
duration_s: 1.6
events: []
