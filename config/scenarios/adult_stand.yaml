# The adult biped stands 5 s on the PD + gravity hold (config/groups/sim-adult.yaml), rigid ground.
name: adult_stand
duration_s: 5
events: []
