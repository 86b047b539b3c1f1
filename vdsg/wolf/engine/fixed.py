"""16.16 fixed point as Wolf3D does it: the sign-magnitude sine table and FixedByFrac (WL_MAIN.C, WL_DRAW.C).

The quarter table is the emulation of BuildTables' float32 loop given in the reference (entry 90 is
65535, not 65536). Sines are stored as (magnitude, negative) pairs, as the original stores a sign
bit over a 16-bit fraction; `fixed_by_frac` multiplies by such a value truncating toward zero.
"""

from __future__ import annotations

from .constants import ANGLES

_QUARTER = (
    0, 1143, 2287, 3429, 4571, 5711, 6850, 7986, 9120, 10252, 11380, 12504, 13625, 14742, 15854, 16961,
    18064, 19160, 20251, 21336, 22414, 23486, 24550, 25606, 26655, 27696, 28729, 29752, 30767, 31772, 32767,
    33753, 34728, 35693, 36647, 37589, 38521, 39440, 40347, 41243, 42125, 42995, 43852, 44695, 45525, 46340,
    47142, 47930, 48702, 49460, 50203, 50931, 51643, 52339, 53019, 53683, 54331, 54963, 55577, 56175, 56755,
    57319, 57864, 58393, 58903, 59395, 59870, 60326, 60763, 61183, 61583, 61965, 62328, 62672, 62997, 63302,
    63589, 63856, 64103, 64331, 64540, 64729, 64898, 65047, 65176, 65286, 65376, 65446, 65496, 65526, 65535,
)


def _build_sines() -> tuple[tuple[int, bool], ...]:
    """sintable[0..449] as BuildTables fills it: later writes (the negative half) win."""
    table: list[tuple[int, bool]] = [(0, False)] * (ANGLES + 90 + 1)
    for i in range(91):
        value = _QUARTER[i]
        table[i] = table[i + ANGLES] = table[ANGLES // 2 - i] = (value, False)
        if ANGLES - i >= 0:
            table[ANGLES - i] = (value, True)
        table[ANGLES // 2 + i] = (value, True)
    return tuple(table)


SINTABLE = _build_sines()


def sin_frac(angle: int) -> tuple[int, bool]:
    """sintable[angle] for an integer angle 0..449 (sign-magnitude)."""
    return SINTABLE[angle]


def cos_frac(angle: int) -> tuple[int, bool]:
    """costable[angle] = sintable[angle + 90]."""
    return SINTABLE[angle + 90]


def fixed_by_frac(a: int, frac: tuple[int, bool]) -> int:
    """FixedByFrac: |a| * magnitude >> 16, sign = sign(a) xor the fraction's sign bit."""
    magnitude, negative = frac
    result = (abs(a) * magnitude) >> 16
    return -result if (a < 0) != negative else result


def c_div(a: int, b: int) -> int:
    """C integer division: truncates toward zero (Python's // floors)."""
    q = abs(a) // abs(b)
    return q if (a < 0) == (b < 0) else -q


def wrap_angle(angle: int) -> int:
    """Into 0..359 the way the original wraps once after adding or subtracting less than 360."""
    if angle >= ANGLES:
        angle -= ANGLES
    if angle < 0:
        angle += ANGLES
    return angle
