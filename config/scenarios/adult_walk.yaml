# The adult biped walks 12 steps (0.4 s each) on the proposed law from a start exactly on its
# reference gait, rigid ground. Needs the walking overlays (config/overlays/adult_walk.yaml):
#   CONFIG_OVERLAY=config/overlays/adult_walk.yaml:config/overlays/adult_walk_start.yaml
name: adult_walk
duration_s: 4.9
events: []
