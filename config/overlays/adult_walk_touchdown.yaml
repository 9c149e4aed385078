# Overlay after config/overlays/adult_walk.yaml: the adult biped on the bounded-touchdown reference
# (config/robots/adult/reference_gait_touchdown.txt, candidate c8 of libs/hzd/README.md: the swing
# sole lands at 1.0 m/s down, 0.3 m/s slip, <= 0.5 rad/s) with Bullet's sub-stepped contact
# (sim.solver, wip-A2), the touchdown at 1 mm pressed in and M1(6) = -8, the combination that walks
# 12 steps in Bullet (AdultWalk.TouchdownReferenceWalksTwelveStepsInBullet). M1(6) = -8 is the value
# Bullet needs, not the restricted map's choice (the map: max|lambda| 2.33 at -8, 0.77 at -4; Bullet
# with -4 falls in step 6): the map's eq. (7) impact is still not Bullet's.
#   tools/stride launch sim-adult --set SCENARIO=$PWD/config/scenarios/adult_walk_touchdown.yaml \
#     --set CONFIG_OVERLAY=$PWD/config/overlays/adult_walk.yaml:$PWD/config/overlays/adult_walk_touchdown.yaml:$PWD/config/overlays/adult_walk_touchdown_start.yaml
sim:
  solver:
    substeps: 4
    contact_erp: 0.005
walking_control:
  hzd:
    reference_file: reference_gait_touchdown.txt
    zmp:
      partial_joint:
        m1: [0, 0, 0, 0, 0, -8, 0, 0, 0, 0]
    stance:
      touchdown_height_m: -0.001
