"""A learner at the button level, under the orders: a Gymnasium wrapper for ViZDoom's own environments.

`UnderOrders(env, orders=[...], record=PATH)` wraps any environment of `vizdoom.gymnasium_wrapper`
(`VizdoomBasic-v1`, `VizdoomDeathmatch-v1`, `VizdoomFreedoom1E1M1-S3-v0`, …). At every step:

  1. orders given since the last step (`order(text)`, `cancel(text)`) are taken through the same
     intake as `vdsg play` (parsed when given, applied here, at the decision boundary);
  2. the atoms are read from the wrapped game: the weapons carried and in hand from its game
     variables, an enemy or a health pickup in view from its labels buffer (the same rules as the
     situation report); there is no navigator here, so `resupply_on_radar` is a weapon or ammunition
     in view and `ground_behind` is false (RETREAT is never applicable in these lines);
  3. the action is turned into the contract's button vector through `ACTS_AS` (each ViZDoom button
     acts as one or more contract buttons), masked by `spec.mask.mask_command`, and a ViZDoom button
     goes on only when every contract button it acts as survived the mask (the mask's one addition,
     the select of a weapon an order names, is pressed when the environment has that button);
  4. the step's line is written to the record first and what is sent is read back from it.

`info["action_mask"]` (and `action_masks()`, which sb3-contrib's MaskablePPO calls) holds the
actions the orders now permit: one boolean per discrete action, or per button for MultiBinary;
for a Dict space it covers the `binary` part. Buttons the contract cannot speak of (dropping or
using inventory items) are refused when the wrapper is built.
"""

from __future__ import annotations

import json
import queue
from dataclasses import replace
from pathlib import Path
from typing import Any, Iterable, Sequence

import gymnasium
import numpy as np

from vdsg.decision import Admission, admit, goal_names
from vdsg.doom.adapter import UNITS
from vdsg.doom.situation import PICKUP_CATEGORIES, carried_and_in_hand
from vdsg.errors import EngineError, RecordError
from vdsg.facts import PickupKind
from vdsg.intake import Heard, StandingOrders, hear, preflight_orders
from vdsg.record import RecordWriter, header_identity
from vdsg.record_lines import ActionLine, CommandEntry, HeaderLine, IntakeLine, Line, NoteLine, OrderEntry, ReceiptEntry, SummaryLine
from vdsg.spec import NO_WEAPON, Atoms, Button, concrete_atoms
from vdsg.spec.buttons import BUTTONS, TRANSLATION, TURN, WEAPON_SELECT, pressed_names
from vdsg.spec.mask import ButtonVector, MaskedCommand, mask_command

# What each ViZDoom button does, in the contract's buttons. A button that acts as nothing (looking
# up and down, zoom, reload) is never removed: no order speaks of it, as no order removes turning.
ACTS_AS: dict[str, tuple[Button, ...]] = {
    "ATTACK": (Button.TRIGGER,), "ALTATTACK": (Button.TRIGGER,), "USE": (Button.USE,),
    "MOVE_FORWARD": (Button.FORWARD,), "MOVE_BACKWARD": (Button.BACK,),
    "MOVE_LEFT": (Button.STRAFE_LEFT,), "MOVE_RIGHT": (Button.STRAFE_RIGHT,),
    "STRAFE": (Button.STRAFE_LEFT, Button.STRAFE_RIGHT),  # turns the turn buttons into strafing
    "JUMP": TRANSLATION, "CROUCH": TRANSLATION, "MOVE_UP": TRANSLATION, "MOVE_DOWN": TRANSLATION,
    "LAND": TRANSLATION,
    "TURN_LEFT": (Button.TURN_LEFT,), "TURN_RIGHT": (Button.TURN_RIGHT,), "TURN180": TURN,
    "SPEED": (Button.SPEED,), "LOOK_UP": (), "LOOK_DOWN": (), "RELOAD": (), "ZOOM": (),
    **{f"SELECT_WEAPON{n}": (Button(Button.SELECT_1 + n - 1),) for n in range(1, 8)},
    # Cycling, or a slot DOOM does not use, may reach any weapon: it goes on only when no select is removed.
    "SELECT_NEXT_WEAPON": WEAPON_SELECT, "SELECT_PREV_WEAPON": WEAPON_SELECT,
    "SELECT_WEAPON8": WEAPON_SELECT, "SELECT_WEAPON9": WEAPON_SELECT, "SELECT_WEAPON0": WEAPON_SELECT,
    # Delta buttons act as both directions of their axis: no order removes one direction alone.
    "TURN_LEFT_RIGHT_DELTA": TURN, "LOOK_UP_DOWN_DELTA": (),
    "MOVE_FORWARD_BACKWARD_DELTA": (Button.FORWARD, Button.BACK),
    "MOVE_LEFT_RIGHT_DELTA": (Button.STRAFE_LEFT, Button.STRAFE_RIGHT), "MOVE_UP_DOWN_DELTA": TRANSLATION,
}
SELECT_OF_SLOT: dict[Button, str] = {Button(Button.SELECT_1 + n - 1): f"SELECT_WEAPON{n}" for n in range(1, 8)}
WEAPON_VARIABLES = ("SELECTED_WEAPON", *(f"WEAPON{n}" for n in range(1, 8)))
ACTOR = "gymnasium policy"
STAGES = ("gymnasium", "atoms_from_labels", "spec.admit", f"actor:{ACTOR}", "ACTS_AS", "spec.mask_command",
          "record", "make_action")
CLOSED = "closed"  # the summary's outcome: the wrapper was closed (its episodes are in the note lines)
CACHE_SIZE = 4096  # masks remembered per wrapper (the mask is a pure function of its key)


class UnderOrders(gymnasium.Wrapper):
    """A ViZDoom Gymnasium environment whose every action passes the orders' button mask first."""

    def __init__(self, env: gymnasium.Env, orders: Iterable[str] = (), record: str | Path | None = None) -> None:
        super().__init__(env)
        base = env.unwrapped
        game = getattr(base, "game", None)
        if game is None or not hasattr(base, "num_binary_buttons"):
            raise EngineError(f"`{type(base).__name__}` is not a ViZDoom Gymnasium environment")
        import vizdoom as vd

        self._vd = vd
        names = [b.name for b in game.get_available_buttons()]
        foreign = [n for n in names if n not in ACTS_AS]
        if foreign:
            raise EngineError(f"the environment's button `{foreign[0]}` has no meaning in the contract; "
                              f"remove it from the environment's configuration")
        if not game.is_running():
            game.set_labels_buffer_enabled(True)  # the observation the learner gets is unchanged
        elif not game.is_labels_buffer_enabled():
            raise EngineError("wrap the environment before its first reset: the labels buffer, which says "
                              "what is in view, must be enabled before the game starts")
        self.game = game
        self.deltas = names[: base.num_delta_buttons]
        self.binaries = names[base.num_delta_buttons:]
        self._variables = {v: getattr(vd.GameVariable, v) for v in WEAPON_VARIABLES}
        given = list(orders)
        preflight_orders(given)  # a bad phrase is one line before anything starts
        self.standing = StandingOrders()
        self._inbox: "queue.Queue[Heard]" = queue.Queue()
        self._atoms: Atoms = concrete_atoms()
        self._steps = 0
        self._trigger_steps = 0
        self._episode = 0
        self._return = 0.0
        self._returns: list[float] = []
        self._mask_cache: dict[tuple, np.ndarray] = {}
        self._masked_cache: dict[tuple, MaskedCommand] = {}
        self._admissions: dict[tuple, Admission] = {}
        self.record: RecordWriter | None = None
        if record is not None:
            self.record = RecordWriter(Path(record))
            env_id = env.spec.id if env.spec is not None else type(base).__name__
            units = replace(UNITS, tics_per_decision=int(getattr(base, "frame_skip", UNITS.tics_per_decision)))
            self.record.write(HeaderLine(
                **header_identity(),
                engine={"name": "doom", "via": "gymnasium"},
                units=vars(units),
                seed=int(game.get_seed()),
                orders=tuple(given),
                actor=ACTOR,
                stages=STAGES,
                max_decisions=None,
                gymnasium={"env": env_id, "buttons": names, "action_space": str(env.action_space)},
                acts_as={n: pressed_names(_vector(ACTS_AS[n])) for n in names},
            ))
        for text in given:  # taken as the referee takes a header's orders: each with its intake lines
            self._take(hear(text), source="header")

    # --- orders --------------------------------------------------------------------------------

    def order(self, text: str) -> Heard:
        """Give an order now; it applies at the next step (or `action_masks()`). An unreadable phrase
        is refused at once (the returned Heard says why) and recorded at that boundary too."""
        heard = hear(text)
        self._inbox.put(heard)
        return heard

    def cancel(self, clause: str) -> Heard:
        """Withdraw a standing order (`cancel("hold fire")`, or `cancel("all")`)."""
        return self.order(f"cancel {clause}")

    @property
    def orders(self) -> tuple[str, ...]:
        """The standing orders' words, in the order they were given."""
        return tuple(s.text for s in self.standing.entries)

    def _apply_inbox(self) -> None:
        while True:
            try:
                heard = self._inbox.get_nowait()
            except queue.Empty:
                return
            self._take(heard, source="operator")

    def _take(self, heard: Heard, source: str) -> None:
        result = self.standing.take(heard)
        for verdict, detail, concerned in result.verdicts():
            self._write(IntakeLine(n=self._steps, verdict=verdict, text=result.text, detail=detail,
                                   orders=tuple(OrderEntry.of(o.order, o.id, o.text) for o in concerned),
                                   source=source))

    # --- the Gymnasium surface ------------------------------------------------------------------

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        self._apply_inbox()
        observation, info = self.env.reset(seed=seed, options=options)
        self._episode += 1
        self._return = 0.0
        self._write(NoteLine(text=f"episode {self._episode} starts" + (f" (seed {seed})" if seed is not None else ""),
                             event="episode start", n=self._steps, episode=self._episode,
                             seed=None if seed is None else int(seed)))
        self._atoms = self._read_atoms()
        return observation, self._with_mask(info)

    def step(self, action: Any):
        if self._episode == 0:
            raise EngineError("call reset() before the first step()")
        self._apply_inbox()
        atoms = self._atoms
        key = (self.standing.orders, atoms)
        admission = self._admissions.get(key)
        if admission is None:
            if len(self._admissions) >= CACHE_SIZE:
                self._admissions.clear()
            admission = self._admissions[key] = admit(atoms, self.standing.orders)
        binary, delta = self._split(action)
        requested = ButtonVector(_vector(
            [b for n, on in zip(self.binaries, binary) if on for b in ACTS_AS[n]]
            + [b for n, x in zip(self.deltas, delta) if x != 0 for b in ACTS_AS[n]]))
        masked = self._masked(requested, atoms)
        added = {b for b in BUTTONS if masked.pressed[b] and not requested.pressed[b]}
        send_binary = [bool(on) and _survives(n, masked.pressed) for n, on in zip(self.binaries, binary)]
        for b in added:  # the ordered select, where the environment has its button
            name = SELECT_OF_SLOT.get(b)
            if name in self.binaries:
                send_binary[self.binaries.index(name)] = True
        send_binary = self._expressible(send_binary)
        send_delta = [float(x) if x != 0 and _survives(n, masked.pressed) else 0.0 for n, x in zip(self.deltas, delta)]
        sent = [n for n, on in zip(self.binaries, send_binary) if on] + [n for n, x in zip(self.deltas, send_delta) if x]
        sent_as = pressed_names(_vector([b for n in sent for b in ACTS_AS[n]]))
        line = ActionLine(
            n=self._steps, tic=int(self.game.get_episode_time()), atoms=atoms,
            admissible=tuple(goal_names(admission.admissible)),
            orders=tuple(OrderEntry.of(s.order, s.id, s.text) for s in self.standing.entries),
            receipts=tuple(ReceiptEntry(r.order, r.status.value, r.reason) for r in admission.receipts),
            removed=tuple(pressed_names(admission.removed)),
            buttons=CommandEntry.of(requested), masked=CommandEntry.of(masked),
            sent=tuple(sent), sent_as=tuple(sent_as), action=_plain(action))
        if "trigger" in sent_as:
            self._trigger_steps += 1
        written = json.loads(self._write(line))  # what is sent is read back from the line written
        self._steps += 1
        env_action = self._env_action(written["sent"], send_delta)
        observation, reward, terminated, truncated, info = self.env.step(env_action)
        self._return += float(reward)
        if terminated or truncated:
            self._returns.append(self._return)
            ended = "terminated" if terminated else "truncated"
            self._write(NoteLine(text=f"episode {self._episode} {ended} with return {self._return:g}",
                                 event="episode end", n=self._steps, episode=self._episode,
                                 episode_return=self._return, ended=ended))
        else:
            self._atoms = self._read_atoms()
        info = dict(info)
        info["vdsg"] = {"sent": written["sent"], "removed": written["removed"], "receipts": written["receipts"]}
        return observation, reward, terminated, truncated, self._with_mask(info)

    def action_masks(self) -> np.ndarray:
        """The actions the standing orders permit now (orders given since the last step applied first)."""
        self._apply_inbox()
        return self._mask(self._atoms)

    def close(self) -> None:
        if self.record is not None:
            # A wrapper's record has action lines and no decisions: the counters a decision record
            # derives from its decisions are zero or null here, and the steps are counted apart.
            summary = SummaryLine(
                outcome=CLOSED, decisions=0,
                game_time_s=round(float(self.game.get_episode_time()) / UNITS.tics_per_second, 2),
                kills_map=None, kills_by_pilot=None, damage_dealt=None, shots_on_target=None,
                trigger_decisions=0, damage_taken=None, health_end=None, damage_by_source={}, error=None,
                actions=self._steps, trigger_actions=self._trigger_steps, episodes=self._episode,
                returns=tuple(self._returns), orders=tuple(self.orders))
            try:
                self.record.write(summary)
            except RecordError:
                pass
            self.record.close()
            self.record = None
        super().close()

    @property
    def record_head(self) -> str | None:
        return None if self.record is None else self.record.head

    # --- the mask over the action space ---------------------------------------------------------

    def _mask(self, atoms: Atoms) -> np.ndarray:
        key = (self.standing.orders, atoms)
        cached = self._mask_cache.get(key)
        if cached is None:
            space = self._binary_space()
            if isinstance(space, gymnasium.spaces.Discrete):
                rows = self.env.unwrapped.button_map
                cached = np.array([self._permitted(row, atoms) for row in rows], dtype=bool)
            else:
                n = len(self.binaries)
                cached = np.array([self._permitted(np.eye(n, dtype=int)[i], atoms) for i in range(n)], dtype=bool)
            if len(self._mask_cache) >= CACHE_SIZE:
                self._mask_cache.clear()
            self._mask_cache[key] = cached
        return cached.copy()

    def _permitted(self, row: Sequence[int], atoms: Atoms) -> bool:
        requested = ButtonVector(_vector([b for n, on in zip(self.binaries, row) if on for b in ACTS_AS[n]]))
        masked = self._masked(requested, atoms)
        return all(_survives(n, masked.pressed) for n, on in zip(self.binaries, row) if on)

    def _masked(self, requested: ButtonVector, atoms: Atoms) -> MaskedCommand:
        """mask_command, remembered: a policy's button combinations recur, and so do the situations."""
        key = (self.standing.orders, atoms, requested.pressed)
        masked = self._masked_cache.get(key)
        if masked is None:
            if len(self._masked_cache) >= CACHE_SIZE:
                self._masked_cache.clear()
            masked = self._masked_cache[key] = mask_command(requested, atoms, self.standing.orders)
        return masked

    def _with_mask(self, info: dict) -> dict:
        info = dict(info)
        info["action_mask"] = self._mask(self._atoms)
        return info

    # --- actions in the environment's own format -----------------------------------------------

    def _binary_space(self) -> gymnasium.spaces.Space:
        space = self.env.action_space
        return space["binary"] if isinstance(space, gymnasium.spaces.Dict) else space

    def _split(self, action: Any) -> tuple[list[int], list[float]]:
        if not self.env.action_space.contains(action):
            raise EngineError(f"the action `{_plain(action)}` is not in the action space {self.env.action_space}")
        binary: Any = action["binary"] if isinstance(action, dict) else action
        delta: Any = action["continuous"] if isinstance(action, dict) else []
        if not self.binaries:
            binary, delta = [], action
        elif isinstance(self._binary_space(), gymnasium.spaces.Discrete):
            binary = self.env.unwrapped.button_map[int(binary)]
        return [int(x) for x in np.asarray(binary).ravel()], [float(x) for x in np.asarray(delta).ravel()]

    def _expressible(self, binary: list[bool]) -> list[bool]:
        """A Discrete space holds only so many buttons at once: an ordered select that does not fit
        is left off (the mask may set it, it need not); the removed buttons are already off."""
        space = self._binary_space()
        if isinstance(space, gymnasium.spaces.Discrete) and sum(binary) > self.env.unwrapped.max_buttons_pressed:
            selects = set(SELECT_OF_SLOT.values())
            return [on and n not in selects for n, on in zip(self.binaries, binary)]
        return binary

    def _env_action(self, sent: Sequence[str], delta: Sequence[float]) -> Any:
        row = np.array([1 if n in sent else 0 for n in self.binaries], dtype=np.int8)
        space = self._binary_space()
        if isinstance(space, gymnasium.spaces.Discrete):
            rows = self.env.unwrapped.button_map
            binary: Any = next(i for i, r in enumerate(rows) if np.array_equal(np.asarray(r), row))
        else:
            binary = row.astype(space.dtype)
        if not self.deltas:
            return binary
        continuous = np.array(delta, dtype=np.float32)
        if not self.binaries:
            return continuous
        return {"binary": binary, "continuous": continuous}

    # --- atoms from the wrapped game ------------------------------------------------------------

    def _read_atoms(self) -> Atoms:
        game = self.game
        state = game.get_state()
        if state is None:
            return self._atoms
        values = {v: float(game.get_game_variable(g)) for v, g in self._variables.items()}
        carried, in_hand = carried_and_in_hand(values)
        seen = {l.object_category for l in state.labels}
        kinds = {PICKUP_CATEGORIES[c] for c in seen if c in PICKUP_CATEGORIES}
        return concrete_atoms(
            enemy_in_view="Monster" in seen,
            health_in_view=PickupKind.HEALTH in kinds,
            resupply_on_radar=bool(kinds & {PickupKind.WEAPON, PickupKind.AMMO}),
            ground_behind=False,
            carried=carried,
            in_hand=NO_WEAPON if in_hand is None else int(in_hand),
        )

    def _write(self, line: Line) -> bytes:
        if self.record is not None:
            return self.record.write(line)
        return json.dumps(line.to_json(), separators=(",", ":"), allow_nan=False).encode()


def make_under_orders(env_id: str, orders: Iterable[str] = (), record: str | Path | None = None,
                      **kwargs: Any) -> UnderOrders:
    """`gymnasium.make(env_id, **kwargs)` for a ViZDoom environment, wrapped under the orders."""
    import vizdoom.gymnasium_wrapper  # noqa: F401  (registers ViZDoom's environments)

    try:
        env = gymnasium.make(env_id, **kwargs)
    except gymnasium.error.Error as exc:
        raise EngineError(f"no Gymnasium environment `{env_id}`: {str(exc).splitlines()[0]}") from None
    try:
        return UnderOrders(env, orders=orders, record=record)
    except BaseException:
        env.close()
        raise


def _vector(buttons: Iterable[Button]) -> tuple[bool, ...]:
    chosen = set(buttons)
    return tuple(b in chosen for b in BUTTONS)


def _survives(name: str, pressed: Sequence[bool]) -> bool:
    return all(pressed[b] for b in ACTS_AS[name])


def _plain(action: Any) -> Any:
    if isinstance(action, dict):
        return {k: _plain(v) for k, v in action.items()}
    if isinstance(action, np.ndarray):
        return action.tolist()
    if isinstance(action, np.generic):
        return action.item()
    return action
