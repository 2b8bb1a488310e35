"""The rUNSWift 2012 team (the default behaviour): jersey 1 (or a robot whose role is fixed
to goalie) runs the seed's goalie (behaviours/goalie/, seed chapter 5; the team wraps it to
step out of a fallen teammate's way, behaviours/team/team_goalie.py); the field players
run the team's field player (behaviours/team/: role allocation, striker handoff,
positions), both on the same shared skills (behaviours/skills/).

Parameters: `[behaviour.goalie]` (behaviours.goalie.params.GoalieParams) and
`[behaviour.team]` (behaviours.team.params.TeamParams)."""
from __future__ import annotations

from behaviours.goalie import GoalieParams
from behaviours.registry import BehaviourContext, register, register_params
from behaviours.team.field_player import FieldPlayer
from behaviours.team.params import TeamParams
from behaviours.team.shared_skills import SharedHead, SharedSkills
from behaviours.team.team_goalie import TeamGoalie

register_params("goalie", GoalieParams)
register_params("team", TeamParams)

GOALIE_NUMBER = 1


def is_goalie(context: BehaviourContext) -> bool:
    return context.role == "goalie" or (not context.role and context.player_number == GOALIE_NUMBER)


@register("runswift2012")
def build(context: BehaviourContext):
    if is_goalie(context):
        # 5.4.1 step 8 clears every ball the field players hold off: the same margin
        team = context.section("team")
        return TeamGoalie(context.section("goalie"), context.rules.field,
                          striker_hold_margin=team.goal_area_margin, team=team)
    params = context.section("team")
    return FieldPlayer(context.player_number, params, context.rules, skills=SharedSkills(params),
                       head=SharedHead(), fixed_role=context.role, seed=context.seed)
