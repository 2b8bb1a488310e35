"""The name match/world/server.py still imports the WiFi emulator by; the emulator is
match/world/wifi.py (it runs in the world process). Remove once server.py imports it
from there."""
from match.world.wifi import WifiEmulator

__all__ = ["WifiEmulator"]
