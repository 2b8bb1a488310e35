"""The rUNSWift 2012 team (the default behaviour): jersey 1 (or a robot whose role is fixed
to goalie) runs the seed's goalie (behaviours/goalie/, seed chapter 5); the field players
run the team's field player (behaviours/team/: role allocation, striker handoff,
positions), both on the same shared skills (behaviours/skills/).

Parameters: `[behaviour.goalie]` (behaviours.goalie.params.GoalieParams) and
`[behaviour.team]` (behaviours.team.params.TeamParams)."""
from __future__ import annotations

from behaviours.goalie import Goalie, GoalieParams
from behaviours.registry import BehaviourContext, register, register_params
from behaviours.team.field_player import FieldPlayer
from behaviours.team.params import TeamParams
from behaviours.team.shared_skills import SharedHead, SharedSkills

register_params("goalie", GoalieParams)
register_params("team", TeamParams)

GOALIE_NUMBER = 1


def is_goalie(context: BehaviourContext) -> bool:
    return context.role == "goalie" or (not context.role and context.player_number == GOALIE_NUMBER)


@register("runswift2012")
def build(context: BehaviourContext):
    if is_goalie(context):
        # 5.4.1 step 8 clears every ball the field players hold off: the same margin
        return Goalie(context.section("goalie"), context.rules.field,
                      striker_hold_margin=context.section("team").goal_area_margin)
    params = context.section("team")
    return FieldPlayer(context.player_number, params, context.rules, skills=SharedSkills(params),
                       head=SharedHead(), fixed_role=context.role, seed=context.seed)
