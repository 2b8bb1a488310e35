"""Kick-off formations: where each jersey stands at a kick-off, in the team frame (own goal
at negative x). The world places robots there at the start; localisation starts from it;
behaviours walk there in READY."""
from __future__ import annotations

from field.presets import RulePreset, preset as rule_preset

# (x fraction of the half length, y fraction of the half width) by jersey; None: the
# striker's spot at the centre circle
_SLOTS = [
    (-0.93, 0.0),    # 1 goalie, in front of the own goal
    None,            # 2 striker: at the circle
    (-0.55, 0.30), (-0.55, -0.30), (-0.30, 0.55), (-0.30, -0.55), (-0.70, 0.0),
]


def kickoff_position_team(number: int, players: int, our_kick_off: bool,
                          rules: RulePreset | None = None) -> tuple[float, float, float]:
    """A legal kick-off pose for jersey `number` in the team frame: all in the own half,
    outside the centre circle unless this is the kicking team's striker."""
    rules = rules or rule_preset("current")
    half_l, half_w = rules.field.half_length, rules.field.half_width
    circle_r = rules.field.centre_circle_diameter / 2.0
    slot = _SLOTS[(number - 1) % len(_SLOTS)]
    if slot is None:
        x = -0.25 if our_kick_off else -(circle_r + 0.30)
        return (x, 0.0, 0.0)
    return (slot[0] * half_l, slot[1] * half_w, 0.0)
