"""Team play for field players: roles and their allocation with the striker handoff,
time to ball, the claim fields of the team message, positions, set plays, the field-player
decision object and the team-play metrics (issue 14)."""
