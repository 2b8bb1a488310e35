"""The team behaviour's own fields in a team message's `extra` bytes: the striker claim,
its strength (the claimant's time to ball), how long it has held the claim, and the
intended kick target. Little-endian, versioned, 11 bytes (the message leaves
robots.comm.team_message.MAX_EXTRA_BYTES = 54):

  tag      "T" (1)                 marks the team behaviour's extra
  version  u8                      1
  flags    u8                      bit 0 claims striker, bit 1 kick target valid,
                                   bit 2 the sender sees the ball in the own goal area (a
                                   field player holds off: the goalie's to clear, seed 5.2)
  strength u16                     time to ball in 10 ms units; 65535: unknown
  held     u16                     s the claim has been held, 10 ms units, saturating
  target   i16, i16                kick target x, y in mm, team frame

A receiver calls `read_claim`: empty or malformed bytes give None and the reason, never an
exception, so a teammate running other code (or a corrupted extra) is ignored, not fatal.
"""
from __future__ import annotations

import math
import struct
from collections.abc import Callable

import msgspec

from robots.comm.team_message import MAX_EXTRA_BYTES

TAG = b"T"
VERSION = 1
_LAYOUT = struct.Struct("<1sBBHHhh")
_PACK = _LAYOUT.pack
SIZE = _LAYOUT.size
assert SIZE <= MAX_EXTRA_BYTES

_FLAG_CLAIM = 0x01
_FLAG_TARGET = 0x02
_FLAG_BALL_IN_GOAL_AREA = 0x04
_KNOWN_FLAGS = _FLAG_CLAIM | _FLAG_TARGET | _FLAG_BALL_IN_GOAL_AREA
_TIME_UNIT = 0.01          # s per count
_TIME_UNKNOWN = 0xFFFF
_TIME_MAX = (_TIME_UNKNOWN - 1) * _TIME_UNIT   # 655.34 s
_MM = 1000.0
_TARGET_MAX = 32.767       # m, what an i16 in mm holds


class ClaimCodecError(ValueError):
    """Bytes that are not a team claim: names the field, the value and what is allowed."""


class TeamClaim(msgspec.Struct, frozen=True):
    claims_striker: bool = False
    strength: float = math.inf              # s, the claimant's time to ball; inf: unknown
    held: float = 0.0                        # s the claim has been held when sent
    kick_target_team: tuple[float, float] | None = None  # m, team frame
    ball_in_own_goal_area: bool = False      # the sender holds off the ball: the goalie's


def encode_claim(claim: TeamClaim) -> bytes:
    """The extra bytes of `claim`; ClaimCodecError for a value the layout cannot carry
    (NaN, a target off any pitch). Strength and held saturate at 655.34 s."""
    return encode_claim_fields(claim.claims_striker, claim.strength, claim.held, claim.kick_target_team,
                               claim.ball_in_own_goal_area)


def encode_claim_fields(claims_striker: bool, strength: float, held: float,
                        kick_target_team: tuple[float, float] | None, ball_in_own_goal_area: bool) -> bytes:
    """encode_claim(TeamClaim(...)) from the fields themselves (a sender encodes one on
    every frame: no Struct made for it)."""
    flags = (_FLAG_CLAIM if claims_striker else 0) | (_FLAG_BALL_IN_GOAL_AREA if ball_in_own_goal_area else 0)
    tx = ty = 0
    if kick_target_team is not None:
        x, y = kick_target_team
        if not (-_TARGET_MAX <= x <= _TARGET_MAX and -_TARGET_MAX <= y <= _TARGET_MAX):
            name, v = ("kick_target_team.x", x) if not (-_TARGET_MAX <= x <= _TARGET_MAX) else ("kick_target_team.y", y)
            raise ClaimCodecError(f"{name}: {v!r}; allowed: -{_TARGET_MAX}..{_TARGET_MAX} m")
        flags |= _FLAG_TARGET
        tx, ty = round(x * _MM), round(y * _MM)
    s_count, h_count = _time_count("strength", strength, True), _time_count("held", held, False)
    key = (flags, s_count, h_count, tx, ty)
    extra = _ENCODED.get(key)
    if extra is None:
        if len(_ENCODED) >= _ENCODED_SIZE:
            _ENCODED.clear()
        extra = _ENCODED[key] = _PACK(TAG, VERSION, flags, s_count, h_count, tx, ty)
    return extra


class LazyExtra(msgspec.Struct, eq=False):
    """Extra bytes encoded when first asked for: `bytes(LazyExtra(encode, args))` gives
    `encode(*args)`.

    A field player makes its extra on every camera frame and a message goes out every few
    seconds: the runtime takes `bytes(intent.extra)` when it sends (robots/runtime.py), so
    the encoding runs for the frames whose extra is sent or read. Compares equal to the
    bytes it stands for, and pickles as them. A Struct: its constructor is C (no Python
    __init__ entered on each call)."""
    encode: Callable[..., bytes]
    args: tuple
    encoded: bytes | None = None

    def __bytes__(self) -> bytes:
        data = self.encoded
        if data is None:
            data = self.encoded = self.encode(*self.args)
        return data

    def __eq__(self, other: object) -> bool:
        if isinstance(other, LazyExtra):
            other = bytes(other)
        return bytes(self) == other if isinstance(other, (bytes, bytearray)) else NotImplemented

    def __ne__(self, other: object) -> bool:
        equal = self.__eq__(other)
        return equal if equal is NotImplemented else not equal

    def __hash__(self) -> int:
        return hash(bytes(self))

    def __len__(self) -> int:
        return len(bytes(self))

    def __repr__(self) -> str:
        return repr(bytes(self))

    def __reduce__(self):
        return (bytes, (bytes(self),))


_ENCODED: dict[tuple[int, int, int, int, int], bytes] = {}
_ENCODED_SIZE = 256        # the latest few hundred distinct extras: a robot standing or walking
#                            slowly encodes the same fields on many frames in a row


def decode_claim(extra: bytes) -> TeamClaim:
    """The claim in `extra`, or ClaimCodecError saying what is wrong with the bytes."""
    extra = bytes(extra)
    if len(extra) != SIZE:
        raise ClaimCodecError(f"extra length: {len(extra)} bytes; allowed: {SIZE}")
    tag, version, flags, strength, held, tx, ty = _LAYOUT.unpack(extra)
    if tag != TAG:
        raise ClaimCodecError(f"extra tag: {tag!r}; allowed: {TAG!r}")
    if version != VERSION:
        raise ClaimCodecError(f"extra version: {version}; allowed: {VERSION}")
    if flags & ~_KNOWN_FLAGS:
        raise ClaimCodecError(f"extra flags: {flags:#04x}; allowed: bits {_KNOWN_FLAGS:#04x}")
    if held == _TIME_UNKNOWN:
        raise ClaimCodecError(f"extra held: {held}; allowed: 0..{_TIME_UNKNOWN - 1}")
    target = (tx / _MM, ty / _MM) if flags & _FLAG_TARGET else None
    return TeamClaim(claims_striker=bool(flags & _FLAG_CLAIM),
                     strength=math.inf if strength == _TIME_UNKNOWN else strength * _TIME_UNIT,
                     held=held * _TIME_UNIT, kick_target_team=target,
                     ball_in_own_goal_area=bool(flags & _FLAG_BALL_IN_GOAL_AREA))


_READ_CACHE: dict[bytes, tuple[TeamClaim | None, str]] = {}
_READ_CACHE_SIZE = 64      # distinct extras kept: a team's latest messages, read every frame


def read_claim(extra: bytes) -> tuple[TeamClaim | None, str]:
    """A receiver's view: (claim, "") or (None, why). Empty extra: (None, "no extra").
    A pure function of the bytes: the answers for the latest few extras are kept (every
    field player reads each teammate's message on every frame until the next arrives)."""
    if not extra:
        return None, "no extra"
    if type(extra) is bytes:
        known = _READ_CACHE.get(extra)
        if known is not None:
            return known
    try:
        answer = decode_claim(extra), ""
    except ClaimCodecError as exc:
        answer = None, str(exc)
    if type(extra) is bytes:
        if len(_READ_CACHE) >= _READ_CACHE_SIZE:
            _READ_CACHE.clear()
        _READ_CACHE[extra] = answer
    return answer


def _time_count(name: str, value: float, inf_ok: bool) -> int:
    if value != value or value < 0.0:
        raise ClaimCodecError(f"{name}: {value!r}; allowed: >= 0 s")
    if value == math.inf:
        if inf_ok:
            return _TIME_UNKNOWN
        raise ClaimCodecError(f"{name}: {value!r}; allowed: finite")
    return min(_TIME_UNKNOWN - 1, round(value / _TIME_UNIT))
