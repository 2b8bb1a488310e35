"""The world's lockstep is pipelined (docs/architecture.md, the tick): tick k is stepped with the robots'
answers to tick k-1's sensor frames, one tick of actuation latency. Real zenoh sessions:
the world server in this process, two fake robots answering through a zenoh client."""
from __future__ import annotations

import threading

from match import config as mc
from match.keys import Keys
from match.messages import RobotHello, encode as encode_msg
from match.world.server import WorldServer, build_world
from match.zenoh_session import free_port, open_session
from robots.interface import ActuatorFrame, decode_sensor_frame, encode
from robots.nao.poses import STAND


def test_tick_k_is_stepped_with_the_answers_to_tick_k_minus_1():
    port = free_port()
    conf = mc.resolve({"match": {"id": "pipe", "players": 1, "max_sim_time": 0.2, "dead_timeout": 10.0},
                       "network": {"port": port}, "world": {"senses": "truth"}})
    world = build_world(conf)
    stepped: list[tuple[int, dict]] = []   # (world tick when stepped, robot -> answered tick)
    real_step = world.step

    def recording_step(frames):
        stepped.append((world.tick, {rid: f.tick for rid, f in frames.items()}))
        real_step(frames)
    world.step = recording_step
    session = open_session(listen=[conf.loopback_endpoint])
    server = WorldServer(conf, world, session)
    keys = Keys(conf.match_id)
    robots = world.robot_ids
    client = open_session(connect=[conf.loopback_endpoint])
    pubs = {rid: client.declare_publisher(keys.robot_out(rid.team, rid.number, "actuators")) for rid in robots}

    def answer(rid):
        def on_sample(sample):
            if str(sample.key_expr).endswith("/sensors"):
                frame = decode_sensor_frame(sample.payload.to_bytes())
                pubs[rid].put(encode(ActuatorFrame(tick=frame.tick, joint_target=list(STAND),
                                                   joint_stiffness=[1.0] * 25)))
        return on_sample
    subs = [client.declare_subscriber(f"{keys.robot(r.team, r.number)}/in/**", answer(r)) for r in robots]
    hello = [client.declare_publisher(keys.robot_out(r.team, r.number, "hello")) for r in robots]
    box: dict = {}
    runner = threading.Thread(target=lambda: box.setdefault("result", server.run()), daemon=True)
    runner.start()
    while runner.is_alive() and not box:
        for r, pub in zip(robots, hello):
            pub.put(encode_msg(RobotHello(team=r.team, number=r.number, pid=1)))
        runner.join(0.2)
    runner.join(30)
    for s in subs:
        s.undeclare()
    server.close()
    client.close()
    session.close()
    assert box["result"]["ticks"] == 20 and box["result"]["deaths"] == 0
    assert stepped[0] == (0, {})                         # nothing answered before tick 0
    for tick, answered in stepped[1:]:
        assert answered == {rid: tick - 1 for rid in robots}, (tick, answered)
