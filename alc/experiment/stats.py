"""The statistics of paired trials: pure Python and numpy, and scipy where a
test needs it (imported when called: scipy.stats takes about 3 s to import).

    mcnemar(a, b)       exact McNemar test on paired successes: a two-sided
                        binomial test (scipy.stats.binomtest) of the discordant pairs
    wilcoxon_log(r)     Wilcoxon signed-rank test on paired log times, i.e. on
                        the logs of the per-pair ratios r (scipy.stats.wilcoxon)
    holm(p)             Holm's step-down adjustment for several comparisons
    bootstrap(x, f)     a percentile bootstrap 95% interval of f over x's rows
"""

from __future__ import annotations

import math
from typing import Callable, Sequence

import numpy as np

from alc.errors import AlcError

EXTRA = "experiment"
RESAMPLES = 2000


class MissingExtra(AlcError):
    """An optional dependency is not installed; ``extra`` names alc's extra that brings it."""

    def __init__(self, module: str, extra: str = EXTRA):
        super().__init__(f"{module} is not installed: pip install 'alc[{extra}]' (or -e '.[{extra}]')")
        self.module, self.extra = module, extra


def scipy_stats():
    try:
        import scipy.stats
    except ImportError:
        raise MissingExtra("scipy") from None
    return scipy.stats


def mcnemar(first: Sequence[bool], second: Sequence[bool]) -> dict:
    """Exact McNemar: b pairs where only ``first`` succeeded, c where only ``second``
    did; p of a two-sided binomial test of b in b + c at 1/2 (1 with no discordant pair)."""
    b = sum(1 for x, y in zip(first, second) if x and not y)
    c = sum(1 for x, y in zip(first, second) if y and not x)
    p = 1.0 if b + c == 0 else float(scipy_stats().binomtest(b, b + c, 0.5).pvalue)
    return {"only_first": b, "only_second": c, "p": p}


def wilcoxon_log(ratios: Sequence[float]) -> float | None:
    """p of the two-sided Wilcoxon signed-rank test that log(ratio) is symmetric
    about 0 (zero differences dropped); 1 when every ratio is 1, None with no pair."""
    logs = np.log(np.asarray(ratios, dtype=float))
    if logs.size == 0:
        return None
    if not np.any(logs):
        return 1.0
    return float(scipy_stats().wilcoxon(logs).pvalue)


def holm(pvalues: Sequence[float | None]) -> list[float | None]:
    """Holm's adjusted p-values, in the order given (None stays None)."""
    indexed = sorted((p, i) for i, p in enumerate(pvalues) if p is not None)
    m = len(indexed)
    adjusted: list[float | None] = [None] * len(pvalues)
    running = 0.0
    for rank, (p, i) in enumerate(indexed):
        running = max(running, min(1.0, (m - rank) * p))
        adjusted[i] = running
    return adjusted


def bootstrap(rows: np.ndarray, statistic: Callable[[np.ndarray], float], seed: int = 0,
              resamples: int = RESAMPLES) -> tuple[float, float] | None:
    """A 95% percentile interval of ``statistic`` over resamples of ``rows`` (the
    first axis), with a fixed seed so the report is reproducible."""
    rows = np.asarray(rows)
    if len(rows) == 0:
        return None
    rng = np.random.Generator(np.random.PCG64(seed))
    values = []
    for _ in range(resamples):
        value = statistic(rows[rng.integers(len(rows), size=len(rows))])
        if value is not None and math.isfinite(value):
            values.append(value)
    if not values:
        return None
    low, high = np.percentile(values, [2.5, 97.5])
    return float(low), float(high)


def mean_sd(values: Sequence[float]) -> tuple[float, float] | None:
    """Mean and sample standard deviation (sd 0 for one value)."""
    array = np.asarray(values, dtype=float)
    if array.size == 0:
        return None
    return float(array.mean()), float(array.std(ddof=1)) if array.size > 1 else 0.0
