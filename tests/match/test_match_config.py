import subprocess
import sys

import pytest

from match import config as mc
from match.commands import run as run_command
from match.cli import build_parser


def test_defaults_and_overrides_resolve():
    conf = mc.resolve({"match": {"players": 3, "seed": 5}, "wifi": {"packet_loss": 0.2,
                       "team": {"1": {"loss_model": "gilbert", "packet_loss": 0.3, "burst": 4}}},
                       "teams": {"away": {"color": "yellow"}}}, {"match.seed": 9, "match.half_length": 30.0})
    assert (conf.players, conf.seed, conf.half_length, conf.away.color) == (3, 9, 30.0, "yellow")
    params = conf.wifi_params()
    assert params.link(0, 1, 2).loss == 0.2 and params.link(1, 1, 2).loss_model == "gilbert"
    assert params.budget == 1200
    assert mc.from_json(mc.to_json(conf)) == conf


@pytest.mark.parametrize("raw, message", [
    ({"match": {"players": 8}}, "match.players: 8; allowed: 1..7 (preset 'current')"),
    ({"match": {"players": "two"}}, "match.players: 'two'; allowed: integer 1..20"),
    ({"match": {"half_lenght": 10}}, "match.half_lenght: unknown key (value 10); allowed keys: dead_timeout"),
    ({"match": {"preset": "2030"}}, "match.preset: '2030'; allowed: current, spl2012"),
    ({"match": {"pace": -1.0}}, "match.pace: -1.0; allowed: number >= 0.0"),
    ({"wifi": {"packet_loss": 1.2}}, "wifi.packet_loss: 1.2; allowed: number >= 0.0 and <= 1.0"),
    ({"wifi": {"loss_model": "none", "packet_loss": 0.3}}, "wifi.packet_loss: 0.3 with loss_model 'none'"),
    ({"wifi": {"team": {"2": {}}}}, "wifi.team.2: unknown team; allowed: 0 (home), 1 (away)"),
    ({"wifi": {"link": [{"team": 0, "sender": 1}]}}, "wifi.link[0].receiver: missing"),
    ({"network": {"connect": "udp/1.2.3.4"}}, "network.connect: 'udp/1.2.3.4'; allowed: tcp/HOST:PORT"),
    ({"teams": {"away": {"team_number": 1}}}, "teams.away.team_number: 1; allowed: different from"),
    ({"video": {}}, "video: unknown section"),
    ({"robots": {"stage_times": "yes"}}, "robots.stage_times: 'yes'; allowed: true or false"),
    ({"robots": {"behaviour": "dance"}}, "robots.behaviour: 'dance'; allowed: "),
    ({"teams": {"home": {"behaviour": "dance"}}}, "teams.home.behaviour: 'dance'; allowed: "),
    ({"behaviour": {"simple": {"walk_sped": 1.0}}}, "behaviour.simple.walk_sped: unknown key (value 1.0)"),
    ({"behaviour": {"simple": {"walk_speed": True}}}, "behaviour.simple.walk_speed: True; allowed: a finite number"),
    ({"behaviour": {"tactics": {}}}, "behaviour.tactics: unknown section; allowed: "),
    ({"teams": {"away": {"behaviour": {"simple": {"max_turn": "fast"}}}}},
     "teams.away.behaviour.simple.max_turn: 'fast'; allowed: a finite number"),
])
def test_each_bad_key_gives_one_clear_error(raw, message):
    with pytest.raises(mc.MatchConfigError) as info:
        mc.resolve(raw)
    assert message in str(info.value)


def test_behaviour_and_its_parameters_per_team_reach_the_robot_processes():
    from match.conductor import Conductor
    from match.robot_process import parse_args
    conf = mc.resolve({"behaviour": {"simple": {"walk_speed": 0.15}},
                       "teams": {"away": {"behaviour": {"name": "simple", "simple": {"max_turn": 0.5}}}}})
    assert conf.home.behaviour_params == {"simple": {"walk_speed": 0.15}}
    assert conf.away.behaviour_params == {"simple": {"walk_speed": 0.15, "max_turn": 0.5}}
    conductor = Conductor.__new__(Conductor)
    conductor.conf, conductor.python = conf, sys.executable
    args = parse_args(conductor.robot_argv(1, 2)[3:])
    assert args.behaviour == "simple" and args.behaviour_params == {"simple": {"walk_speed": 0.15, "max_turn": 0.5}}
    from match.robot_process import build_behaviour
    behaviour = build_behaviour(args)
    assert behaviour.params.walk_speed == 0.15 and behaviour.params.max_turn == 0.5


def test_malformed_toml_names_the_file(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[match\nplayers = 2\n")
    with pytest.raises(mc.MatchConfigError, match="not valid TOML"):
        mc.load(str(bad))


def test_malformed_config_starts_no_process(tmp_path, monkeypatch):
    bad = tmp_path / "bad.toml"
    bad.write_text("[match]\nplayers = 2\n[wifi]\nloss_model = 'carrier-pigeon'\n")
    # the parser imports every command (mujoco among them, which runs a subprocess on its
    # first import): built before Popen is watched
    args = build_parser().parse_args(["run", "--config", str(bad)])
    started = []
    monkeypatch.setattr(subprocess, "Popen", lambda *a, **k: started.append(a))
    with pytest.raises(mc.MatchConfigError, match="wifi.loss_model: 'carrier-pigeon'; allowed: none, bernoulli, gilbert"):
        run_command.run(args)
    assert started == []


def test_cli_prints_the_config_error_and_exits_2(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[match]\nplayers = 0\n")
    proc = subprocess.run([sys.executable, "-m", "match.cli", "run", "--config", str(bad)],
                          capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    assert "spl-match run: error: match.players: 0; allowed: integer 1..20" in proc.stderr
    assert "match time" not in proc.stdout and "result" not in proc.stdout


def test_perception_level_is_validated_and_reaches_the_config():
    from match import config as mc
    assert mc.resolve({}).perception == "simulated"
    assert mc.resolve({"world": {"perception": "perfect"}}).perception == "perfect"
    with pytest.raises(mc.MatchConfigError, match=r"world\.perception: 'oracle'; allowed: simulated, perfect"):
        mc.resolve({"world": {"perception": "oracle"}})
    with pytest.raises(mc.MatchConfigError, match=r"output\.gc_udp: 'yes'; allowed: true or false"):
        mc.resolve({"output": {"gc_udp": "yes"}})
