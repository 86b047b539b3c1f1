"""Enemy state tables (WL_ACT2.C statetype lists): sprite, tics, think, end action, next state.

Sprite numbers are the WL6 sprite enum (WL_DEF.H); with VSWAP data they select real shapes, and
without it only the state's phase (standing, chasing, shooting, ...) is drawn. Think and action
names are dispatched by thinking.py.
"""

from __future__ import annotations

from .constants import DOG, GRETEL, GUARD, HANS, MUTANT, OFFICER, SS
from .world import State

# first sprite of each kind's groups: (stand, walk1, walk2, walk3, walk4)
_WALK = {
    GUARD: (50, 58, 66, 74, 82), SS: (138, 146, 154, 162, 170), MUTANT: (187, 195, 203, 211, 219),
    OFFICER: (238, 246, 254, 262, 270), DOG: (99, 99, 107, 115, 123),
}
# (pain1, pain2) for the two-view pain frames, and the death sequence shapes (last = corpse)
_PAIN = {GUARD: (90, 94), SS: (178, 182), MUTANT: (227, 231), OFFICER: (278, 282)}
_DEATH = {
    GUARD: ((91, 92, 93, 95), 15), SS: ((179, 180, 181, 183), 15), OFFICER: ((279, 280, 281, 283, 284), 11),
    MUTANT: ((228, 229, 230, 232, 233), 7), DOG: ((131, 132, 133, 134), 15),
}
# shooting sequences: (shape, tics, fires at the end)
_SHOOT = {
    GUARD: ((96, 20, False), (97, 20, True), (98, 20, False)),
    OFFICER: ((285, 6, False), (286, 20, True), (287, 10, False)),
    SS: ((184, 20, False), (185, 20, True), (186, 10, False), (185, 10, True), (186, 10, False),
         (185, 10, True), (186, 10, False), (185, 10, True), (186, 10, False)),
    MUTANT: ((234, 6, True), (235, 20, False), (236, 10, True), (237, 20, False)),
}
_BOSS = {HANS: 296, GRETEL: 385}  # W1..W4, SHOOT1..3, DEAD, DIE1..3 follow in this order


def _s(states: dict[str, State], name: str, phase: str, rotate: int, shape: int, tics: int,
       think: str | None, action: str | None, nxt: str) -> None:
    states[name] = State(name, phase, rotate, shape, tics, think, action, nxt)


def _walk_cycle(states: dict[str, State], prefix: str, phase: str, walks: tuple[int, ...], think: str,
                long: int, short: int, pause: int, rotate: int = 1) -> None:
    """The 6-state walk loop shared by patrol (20, 5, 15) and chase (10, 3, 8) sequences."""
    w1, w2, w3, w4 = walks
    _s(states, f"{prefix}1", phase, rotate, w1, long, think, None, f"{prefix}1s")
    _s(states, f"{prefix}1s", phase, rotate, w1, pause, None, None, f"{prefix}2")
    _s(states, f"{prefix}2", phase, rotate, w2, short, think, None, f"{prefix}3")
    _s(states, f"{prefix}3", phase, rotate, w3, long, think, None, f"{prefix}3s")
    _s(states, f"{prefix}3s", phase, rotate, w3, pause, None, None, f"{prefix}4")
    _s(states, f"{prefix}4", phase, rotate, w4, short, think, None, f"{prefix}1")


def _death(states: dict[str, State], shapes: tuple[int, ...], tics: int, dead_tics: int = 0) -> None:
    for k, shape in enumerate(shapes[:-1]):
        _s(states, f"die{k + 1}", "dying", 0, shape, tics, None, "A_DeathScream" if k == 0 else None,
           f"die{k + 2}" if k + 2 < len(shapes) else "dead")
    _s(states, "dead", "dead", 0, shapes[-1], dead_tics, None, None, "dead")


def _soldier(kind: str) -> dict[str, State]:
    states: dict[str, State] = {}
    stand, *walks = _WALK[kind]
    _s(states, "stand", "standing", 1, stand, 0, "T_Stand", None, "stand")
    _walk_cycle(states, "path", "patrol", tuple(walks), "T_Path", 20, 15, 5)
    _walk_cycle(states, "chase", "chasing", tuple(walks), "T_Chase", 10, 8, 3)
    for name, shape in zip(("pain", "pain1"), _PAIN[kind]):
        _s(states, name, "pain", 2, shape, 10, None, None, "chase1")
    seq = _SHOOT[kind]
    for k, (shape, tics, fires) in enumerate(seq):
        nxt = f"shoot{k + 2}" if k + 1 < len(seq) else "chase1"
        _s(states, f"shoot{k + 1}", "shooting", 0, shape, tics, None, "T_Shoot" if fires else None, nxt)
    shapes, tics = _DEATH[kind]
    _death(states, shapes, tics)
    return states


def _dog() -> dict[str, State]:
    states: dict[str, State] = {}
    walks = _WALK[DOG][1:]
    # SPEC: standing dogs do not exist in the original (SpawnStand has no dog case and corrupts the
    # previous actor); here they stand like a guard and chase like a dog.
    _s(states, "stand", "standing", 1, walks[0], 0, "T_Stand", None, "stand")
    _walk_cycle(states, "path", "patrol", walks, "T_Path", 20, 15, 5)
    _walk_cycle(states, "chase", "chasing", walks, "T_DogChase", 10, 8, 3)
    jumps = ((135, None), (136, "T_Bite"), (137, None), (135, None))
    for k, (shape, action) in enumerate(jumps):
        _s(states, f"jump{k + 1}", "shooting", 0, shape, 10, None, action, f"jump{k + 2}")
    _s(states, "jump5", "shooting", 0, walks[0], 10, None, None, "chase1")
    shapes, tics = _DEATH[DOG]
    _death(states, shapes, tics, dead_tics=15)  # the dog's corpse state loops every 15 tics
    return states


def _boss(kind: str) -> dict[str, State]:
    base = _BOSS[kind]
    states: dict[str, State] = {}
    _s(states, "stand", "standing", 0, base, 0, "T_Stand", None, "stand")
    _walk_cycle(states, "chase", "chasing", (base, base + 1, base + 2, base + 3), "T_Chase", 10, 8, 3, rotate=0)
    _s(states, "shoot1", "shooting", 0, base + 4, 30, None, None, "shoot2")
    for k in range(2, 8):
        _s(states, f"shoot{k}", "shooting", 0, base + 5 + (k % 2 == 1), 10, None, "T_Shoot", f"shoot{k + 1}")
    _s(states, "shoot8", "shooting", 0, base + 4, 10, None, None, "chase1")
    _death(states, (base + 8, base + 9, base + 10, base + 7), 15)
    return states


def _dead_guard() -> dict[str, State]:
    states: dict[str, State] = {}
    _s(states, "stand", "dead", 0, 95, 0, None, None, "stand")
    return states


STATE_TABLES: dict[str, dict[str, State]] = {
    GUARD: _soldier(GUARD), OFFICER: _soldier(OFFICER), SS: _soldier(SS), MUTANT: _soldier(MUTANT),
    DOG: _dog(), HANS: _boss(HANS), GRETEL: _boss(GRETEL), "dead guard": _dead_guard(),
}
