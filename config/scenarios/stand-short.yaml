# Stand 3 s (determinism and quick checks).
name: stand-short
duration_s: 3
events: []
