"""Skills: small pure functions from the blackboard (and explicit time) to motion and head
requests, shared by the roles. Each module is one skill:

- walk.py      walk_to_point: walk to a team-frame pose, facing a point, avoiding robots
- search.py    search_for_ball: turn towards a hint or in a circle
- lost_scan.py lost_scan_skill: turn slowly left and right, the head scanning near features
- head.py      track_ball and localise: the two head skills of seed 5.8
- striker.py   striker: approach the ball from behind on the line to a target, align, kick
"""
