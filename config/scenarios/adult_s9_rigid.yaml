# Steering paper S9 on the rigid ground: the start on the reference with the initial errors
# 0.01 rad on q2, 0.01 rad/s on q2 rate and theta rate (config/overlays/adult_s9_start.yaml), 10
# steps; the law from the overlays (adult_walk.yaml: proposed; + adult_classical.yaml: eq. 38).
name: adult_s9_rigid
duration_s: 4.1
events: []
