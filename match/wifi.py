"""The names the modules not yet moved over import the WiFi emulator by (match/world/server.py,
match/recording/, match/scenario/); the emulator is match/world/wifi.py (it runs in the world
process). Remove once they import it from there."""
from match.world.wifi import (LOSS_MODELS, LinkCounters, LinkParams, TeamCounters, WifiConfigError,
                              WifiCounters, WifiEmulator, WifiParams, message_budget)

__all__ = ["LOSS_MODELS", "LinkCounters", "LinkParams", "TeamCounters", "WifiConfigError", "WifiCounters",
           "WifiEmulator", "WifiParams", "message_budget"]
