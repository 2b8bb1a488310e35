"""Illegal defender: more of a team's robots in its own goal area than the rules allow
(a foot touching the area counts). In SET the extras closest to the area's border are
penalized, in play the latest to enter; the goalkeeper never."""
from __future__ import annotations

from typing import TYPE_CHECKING

from field import zones
from gamecontroller.game import State
from gamecontroller.referee_view import RobotView, parse_robot_key
from gamecontroller.wire import Penalty

if TYPE_CHECKING:
    from gamecontroller.referee import Referee


def judge(ref: Referee, robots: dict[str, RobotView]) -> None:
    limit = ref.config.goal_area_max_defenders
    for team in (0, 1):
        sign = ref.own_sign(team)
        inside = []
        for key, robot in robots.items():
            if robot.team != team or ref.penalized(key):   # key is robot's own key
                continue
            track = ref.track(key)
            if in_goal_area(ref, robot, sign):
                if track.in_goal_area_since is None:
                    track.in_goal_area_since = ref.now
                inside.append(key)
            else:
                track.in_goal_area_since = None
        if len(inside) <= limit:
            continue
        keeper = ref.game.teams[team].goalkeeper
        if ref.game.state == State.SET:   # the extras closest to the area's border
            inside.sort(key=lambda k: (parse_robot_key(k)[1] != keeper,
                                       -depth_in_goal_area(ref, robots[k], sign)))
        else:                              # the latest to enter
            inside.sort(key=lambda k: (parse_robot_key(k)[1] != keeper,
                                       ref.track(k).in_goal_area_since, k))
        for key in inside[limit:]:
            ref.penalize(key, Penalty.ILLEGAL_POSITION,
                         f"illegal defender: {len(inside)} robots of team {team} in their "
                         f"goal area (at most {limit})")


def in_goal_area(ref: Referee, robot: RobotView, sign: int) -> bool:
    """The torso or a foot (the torso moved by the foot margin along x or y) in the goal
    area of the team whose own goal is at x sign * half_length."""
    m = ref.params.goal_area_foot_margin
    x, y = robot.pose_field[0], robot.pose_field[1]
    d = ref.rules.field
    # most robots are far from the area: none of the five points can be in it when the
    # torso is more than the margin (and a rounding guard) outside the area's box
    h, reach = d.line_width / 2.0, m + 1e-6
    depth = sign * x
    if depth < d.half_length - d.goal_area_length - h - reach or depth > d.half_length + h + reach \
            or abs(y) > d.goal_area_width / 2.0 + h + reach:
        return False
    return any(zones.in_goal_area(d, (x + dx, y + dy), sign)
               for dx, dy in ((0, 0), (m, 0), (-m, 0), (0, m), (0, -m)))


def depth_in_goal_area(ref: Referee, robot: RobotView, sign: int) -> float:
    """How far inside the goal area the torso is (its distance to the nearest border)."""
    d = ref.rules.field
    x_in = d.half_length - sign * robot.pose_field[0]
    return min(x_in, d.goal_area_length - x_in, d.goal_area_width / 2 - abs(robot.pose_field[1]))
