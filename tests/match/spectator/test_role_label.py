"""The spectator's role label: role, state, head action and the striker claims."""
from match.recording.schemas import RobotDebug
from match.spectator.overlays import role_label


def debug(role, decision, sub="strike", head="track_ball"):
    return RobotDebug(sim_time=1.0, team=0, number=2, role=role, behaviour_state="playing",
                      sub_state=sub, head_action=head, decision=decision)


def test_a_claiming_striker_is_marked():
    assert role_label(2, debug("striker", {"claims": True, "striker": 2})) == \
        "2 striker [claims] · playing/strike · track_ball"


def test_a_player_that_does_not_claim_names_the_striker_it_believes_in():
    assert role_label(4, debug("supporter", {"claims": False, "striker": 2}, sub="support")) == \
        "4 supporter [striker 2] · playing/support · track_ball"


def test_no_striker_known_and_the_goalie_have_no_tag():
    assert role_label(3, debug("defender", {"claims": False, "striker": 0}, sub="defend", head="")) == \
        "3 defender · playing/defend"
    assert role_label(1, debug("goalie", {"step": 3}, sub="")) == "1 goalie · playing · track_ball"
