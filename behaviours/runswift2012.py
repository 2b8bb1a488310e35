"""The rUNSWift 2012 team (the default behaviour): jersey 1 (or a robot whose role is fixed
to goalie) runs the seed's goalie (behaviours/goalie/, seed chapter 5); the field players
run the team's field-player behaviour.

Parameters: `[behaviour.goalie]` (behaviours.goalie.params.GoalieParams)."""
from __future__ import annotations

from behaviours.goalie import Goalie, GoalieParams
from behaviours.registry import BehaviourContext, register, register_params
from behaviours.simple import SimpleBehaviour

register_params("goalie", GoalieParams)

GOALIE_NUMBER = 1


def is_goalie(context: BehaviourContext) -> bool:
    return context.role == "goalie" or (not context.role and context.player_number == GOALIE_NUMBER)


@register("runswift2012")
def build(context: BehaviourContext):
    if is_goalie(context):
        return Goalie(context.section("goalie"), context.rules.field)
    return SimpleBehaviour(context.players, context.section("simple"), context.rules)
