"""Scenarios: a situation as a TOML file (robots, ball, GameController state, WiFi, timed
actions of the test director, expectations), run through the real match processes and
judged from the recording (docs/scenarios.md)."""
