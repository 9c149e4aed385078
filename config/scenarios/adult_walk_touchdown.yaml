# The adult biped walks 12 steps (0.51 s each) on the proposed law from a start exactly on its
# bounded-touchdown reference (reference_gait_touchdown.txt), rigid ground. Overlays:
#   CONFIG_OVERLAY=config/overlays/adult_walk.yaml:config/overlays/adult_walk_touchdown.yaml:config/overlays/adult_walk_touchdown_start.yaml
name: adult_walk_touchdown
duration_s: 6.0
events: []
