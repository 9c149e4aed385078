# S1: stand still for 10 s.
name: stand
duration_s: 10
events: []
