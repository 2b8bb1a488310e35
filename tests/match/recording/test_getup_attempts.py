"""Get-up attempts read from a robot's active motions (match/recording/getup_attempts.py)."""
from match.recording.getup_attempts import Attempt, attempts, figures, goal_part


def test_attempts_end_at_the_next_motion_and_say_how():
    rows = [(0.0, "0/2", "walk", False), (0.1, "0/2", "fallen", False),
            (0.5, "0/2", "getup_back", False), (0.6, "0/3", "getup_front", True),
            (3.2, "0/2", "fallen", False),            # fell back 2.7 s in
            (3.9, "0/2", "getup_back", False), (4.0, "0/3", "fallen", True),
            (13.4, "0/2", "to_stance", False),        # up
            (14.0, "1/4", "getup_front", False), (15.0, "1/4", "limp", False)]
    got = attempts(rows)
    assert [(a.robot, a.motion, a.start, a.outcome, a.penalized) for a in got] == [
        ("0/2", "getup_back", 0.5, "fell_back", False), ("0/3", "getup_front", 0.6, "fell_back", True),
        ("0/2", "getup_back", 3.9, "ok", False), ("1/4", "getup_front", 14.0, "cut", False)]
    assert got[0].duration == 2.7 and got[2].duration == 9.5


def test_figures_count_failures_by_what_touched_the_robot():
    atts = [Attempt("0/2", "getup_back", 0.0, 5.5, "fell_back", touched_by=("teammate standing",)),
            Attempt("0/2", "getup_back", 6.0, 9.5, "ok"),
            Attempt("0/3", "getup_front", 1.0, 3.7, "fell_back", penalized=True),
            Attempt("0/4", "getup_front", 2.0, 1.0, "cut")]
    f = figures(atts)
    assert (f["attempts"], f["ended"], f["fell_back"]) == (4, 3, 2)
    assert f["by_touch"] == {"nothing": {"attempts": 1, "fell_back": 0},
                             "nothing (penalized, off the field)": {"attempts": 1, "fell_back": 1},
                             "teammate standing": {"attempts": 1, "fell_back": 1}}


def test_the_goal_frame_is_a_touch_and_the_carpet_is_not():
    from field.pitch import pitch_spec   # the names the pitch gives its goal geoms
    from field.presets import preset
    names = {g.name for g in pitch_spec(preset("current")).geoms if g.name}
    goal = sorted(n for n in names if goal_part(n) is not None)
    assert {goal_part(n) for n in goal} == {"goal post", "goal net"}
    assert goal_part("goal_pos_post_left") == "goal post" and goal_part("goal_neg_crossbar") == "goal post"
    assert goal_part("goal_pos_net_back") == "goal net"
    assert all(goal_part(n) is None for n in names - set(goal))
