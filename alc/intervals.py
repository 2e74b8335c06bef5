"""The bounds of clingo's integer operations over intervals, for C139: what
`+`, `-`, `*`, `/`, `\\` and `|t|` can reach for operands within bounds, and
which divisions stop clingo with an arithmetic fault instead of giving a value."""

from __future__ import annotations

from alc.signature import INTEGERS


def bounds(op: str, left: tuple[int, int], right: tuple[int, int] | None = None) -> tuple[int, int] | None:
    """The bounds of ``left op right`` (of ``|left|`` for op "||") for operands
    within their bounds: None where no value is defined (a divisor that can only
    be 0). Division and remainder are clingo's: the quotient truncated toward
    zero, and the remainder with the sign of the dividend."""
    if op == "||":
        low, high = left
        return (0 if low <= 0 <= high else min(abs(low), abs(high))), max(abs(low), abs(high))
    if op == "+":
        return left[0] + right[0], left[1] + right[1]
    if op == "-":
        return left[0] - right[1], left[1] - right[0]
    if op == "*":
        products = [a * b for a in left for b in right]
        return min(products), max(products)
    # A divisor's bounds without 0, in the parts of one sign (where the quotient is
    # monotone in both operands, so its bounds are at the corners).
    divisors = [(low, high) for low, high in ((right[0], min(right[1], -1)), (max(right[0], 1), right[1]))
                if low <= high]
    if not divisors:
        return None
    if op == "/":
        quotients = [truncated(a, b) for low, high in divisors for a in left for b in (low, high)]
        return min(quotients), max(quotients)
    largest = max(max(abs(low), abs(high)) for low, high in divisors) - 1
    return (max(left[0], -largest) if left[0] < 0 else 0), (min(left[1], largest) if left[1] > 0 else 0)


def truncated(a: int, b: int) -> int:
    """clingo's a / b: rounded toward zero (Python's // rounds down)."""
    quotient = abs(a) // abs(b)
    return quotient if (a < 0) == (b < 0) else -quotient


def faults(left: tuple[int, int], right: tuple[int, int]) -> bool:
    """Whether a division or remainder can be of the least integer by -1, which is
    an arithmetic fault in clingo, not a value (the remainder too)."""
    return left[0] <= INTEGERS.start and right[0] <= -1 <= right[1]
