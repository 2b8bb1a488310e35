"""The referee's per-tick shortcuts judge exactly as the plain rules do."""
from __future__ import annotations

from hypothesis import given, settings, strategies as st

from field import zones
from gamecontroller import actions as a
from gamecontroller.referee import Referee
from gamecontroller.referee_view import RobotView
from gamecontroller.wire import Penalty
from tests.gamecontroller.scripted import ScriptedMatch


def _five_points_in_goal_area(referee: Referee, x: float, y: float, sign: int) -> bool:
    m = referee.params.goal_area_foot_margin
    return any(zones.in_goal_area(referee.rules.field, (x + dx, y + dy), sign)
               for dx, dy in ((0, 0), (m, 0), (-m, 0), (0, m), (0, -m)))


_REFEREES = {name: Referee(config=ScriptedMatch(preset=name).referee.config) for name in ("current", "spl2012")}


@settings(max_examples=400, deadline=None)
@given(st.sampled_from(sorted(_REFEREES)), st.sampled_from([-1, 1]),
       st.one_of(st.floats(-5.5, 5.5), st.sampled_from([-4.5, -3.9, -3.96, 3.9, 3.96, 4.5, 4.58, -4.58])),
       st.one_of(st.floats(-3.5, 3.5), st.sampled_from([-1.1, 1.1, 1.18, -1.18, 0.0])))
def test_goal_area_quick_reject_agrees_with_the_five_point_rule(preset, sign, x, y):
    referee = _REFEREES[preset]
    robot = RobotView(0, 2, (x, y, 0.0))
    assert referee._in_goal_area(robot, sign) == _five_points_in_goal_area(referee, x, y, sign)


def test_a_penalty_given_between_ticks_is_noticed_once():
    m = ScriptedMatch()
    m.add(0, 1, -4.3, 0.0)
    m.add(0, 2, -2.0, 1.0)
    m.add(1, 1, 4.3, 0.0)
    m.to_playing()
    quiet = m.run(0.5)
    assert all(not d.penalties for d in quiet)          # no action, nothing to notice
    m.referee.apply(a.PenalizePlayer(0, 2, Penalty.PLAYER_PUSHING), "operator: pushing", "0/2")
    first, second = m.tick(), m.tick()
    assert [(p.robot, p.penalty, p.reason) for p in first.penalties] == \
        [("0/2", int(Penalty.PLAYER_PUSHING), "operator: pushing")]
    assert second.penalties == []
    assert [e.kind for e in first.events if e.kind == "penalty"] == ["penalty"]


def test_a_bad_robot_key_is_still_refused():
    referee = Referee()
    for key in ("0/21", "2/1", "x"):
        try:
            referee._penalized(key)
        except ValueError as exc:
            assert "robot" in str(exc)
        else:
            raise AssertionError(f"{key!r} accepted")
