"""`spl-match run`: one match with every robot in its own process."""
from __future__ import annotations

import argparse
import signal
import threading

from match import config as match_config
from match.conductor import Conductor


def register(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser(
        "run", help="run one match (world, GameController, one process per robot)",
        description="Run one match. Flags override the TOML config (--config).")
    p.add_argument("--config", metavar="FILE", help="TOML match config")
    p.add_argument("--players", type=int, metavar="N", help="players per team")
    p.add_argument("--half-length", type=float, metavar="SECONDS", help="simulated seconds per half")
    p.add_argument("--seed", type=int, metavar="S")
    p.add_argument("--packet-loss", type=float, metavar="P", help="team message loss 0..1")
    p.add_argument("--loss-model", choices=("none", "bernoulli", "gilbert"))
    p.add_argument("--burst", type=float, metavar="B", help="gilbert: mean burst length (messages)")
    p.add_argument("--pace", type=float, metavar="F", help="real-time factor cap (1.0 to watch)")
    p.add_argument("--record", metavar="FILE.mcap", help="record the match")
    p.add_argument("--view", action="store_true", default=None, help="start the spectator")
    p.add_argument("--stage-times", action="store_true", default=None,
                   help="robots measure each stage's CPU time; the tables go beside the log "
                        "(FILE.stage_times.json; without --record: MATCH_ID.stage_times.json here)")
    p.add_argument("--perception", choices=("simulated", "perfect"),
                   help="cameras: noisy percepts (default) or noise-free ground truth in view")
    p.add_argument("--gc-udp", action="store_true", default=None,
                   help="also broadcast GameController packets on UDP 127.0.0.1:3838 and accept "
                        "return packets on 3939, for real SPL tools")
    p.add_argument("--connect", metavar="ENDPOINT", help="endpoint robots connect to (tcp/HOST:PORT)")
    p.add_argument("--listen", metavar="ENDPOINT", action="append",
                   help="also listen here (beyond loopback); repeatable")
    p.add_argument("--remote-robot", metavar="TEAM/NUMBER", action="append",
                   help="do not start this robot here: it runs on another host and joins with "
                        "the printed `spl-match robot ... --connect` command (needs --listen); repeatable")
    p.add_argument("--port", type=int, metavar="P", help="world's loopback port")
    p.add_argument("--match-id", metavar="ID")
    p.set_defaults(func=run)


def overrides(args: argparse.Namespace) -> dict:
    return {
        "match.players": args.players, "match.half_length": args.half_length,
        "match.seed": args.seed, "match.pace": args.pace, "match.id": args.match_id,
        "wifi.packet_loss": args.packet_loss, "wifi.loss_model": args.loss_model,
        "wifi.burst": args.burst, "output.record": args.record, "output.view": args.view,
        "output.gc_udp": args.gc_udp, "robots.stage_times": args.stage_times, "world.perception": args.perception,
        "network.connect": args.connect, "robots.remote": args.remote_robot, "network.listen": args.listen, "network.port": args.port,
    }


def _interrupt(signum, frame):
    raise KeyboardInterrupt


def run(args: argparse.Namespace) -> int:
    conf = match_config.load(args.config, overrides(args))  # every error before any process
    if threading.current_thread() is threading.main_thread():
        # Ctrl-C and a plain `kill` both end the match cleanly (also when started in the
        # background, where a shell leaves SIGINT ignored)
        signal.signal(signal.SIGINT, _interrupt)
        signal.signal(signal.SIGTERM, _interrupt)
    conductor = Conductor(conf)
    result = conductor.run()
    if result.error:  # keep the processes' logs for the user
        print(f"logs: {conductor.workdir}")
        return 1
    conductor.cleanup()
    return 130 if result.interrupted else 0
