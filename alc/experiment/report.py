"""Table 1 from runs.csv: accuracy and time of each system as factors of mixed.

Per sweep point, per system: its runs, successes (the goal holds in the world
at the end), accuracy with a bootstrap 95% interval, and accuracy as a factor of
mixed's (with its interval, pairs resampled); time as the mean ± sd of the
per-pair ratio system/mixed over the pairs where both succeeded, separately for
simulated time (the world's seconds) and wall time, with the absolute means
beside; an exact McNemar test on success and a Wilcoxon signed-rank test on
paired log simulated times, each against mixed, their p-values adjusted by
Holm's method across every comparison of the table.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from alc.experiment import stats

BASE = "mixed"
TABLE_MD, TABLE_JSON = "table1.md", "table1.json"


def _pairs(rows: list[dict], point: str, system: str) -> list[tuple[dict, dict]]:
    base = {r["trial"]: r for r in rows if r["point"] == point and r["system"] == BASE}
    other = {r["trial"]: r for r in rows if r["point"] == point and r["system"] == system}
    return [(base[t], other[t]) for t in sorted(base.keys() & other.keys())]


def _ratio_figures(pairs, key: str) -> dict:
    both = [(m[key], o[key]) for m, o in pairs if m["success"] and o["success"] and m[key] > 0 and o[key] > 0]
    ratios = [o / m for m, o in both]
    figure = stats.mean_sd(ratios)
    interval = stats.bootstrap(np.array(ratios), lambda x: float(np.mean(x))) if ratios else None
    return {"pairs": len(ratios), "ratio_mean": figure[0] if figure else None,
            "ratio_sd": figure[1] if figure else None, "ratio_ci": interval, "ratios": ratios,
            "absolute_mean": stats.mean_sd([o for _, o in both])[0] if both else None,
            "base_absolute_mean": stats.mean_sd([m for m, _ in both])[0] if both else None}


def table(rows: list[dict], systems: list[str]) -> dict:
    """The table's figures: {"points": [{point, systems: {name: figures}}], "tests": ...}."""
    points = list(dict.fromkeys(r["point"] for r in sorted(rows, key=lambda r: (r["point"], r["trial"]))))
    out, tests = [], []
    for point in points:
        entry = {"point": point, "systems": {}}
        for system in systems:
            mine = [r for r in rows if r["point"] == point and r["system"] == system]
            if not mine:
                continue
            success = np.array([r["success"] for r in mine], dtype=float)
            figures = {"runs": len(mine), "successes": int(success.sum()),
                       "errors": sum(1 for r in mine if r["outcome"] == "error"),
                       "accuracy": float(success.mean()),
                       "accuracy_ci": stats.bootstrap(success, lambda x: float(np.mean(x))),
                       "outcomes": _count(r["outcome"] for r in mine),
                       "world_seconds_mean": stats.mean_sd([r["world_seconds"] for r in mine if r["success"]]),
                       "wall_seconds_mean": stats.mean_sd([r["wall_seconds"] for r in mine if r["success"]])}
            if system != BASE:
                pairs = _pairs(rows, point, system)
                paired = np.array([[m["success"], o["success"]] for m, o in pairs], dtype=float)

                def factor(x):
                    return float(x[:, 1].mean() / x[:, 0].mean()) if x[:, 0].mean() > 0 else None

                figures["pairs"] = len(pairs)
                figures["accuracy_factor"] = factor(paired) if len(paired) else None
                figures["accuracy_factor_ci"] = stats.bootstrap(paired, factor) if len(paired) else None
                figures["mcnemar"] = stats.mcnemar([m["success"] for m, _ in pairs], [o["success"] for _, o in pairs])
                figures["world_time"] = _ratio_figures(pairs, "world_seconds")
                figures["wall_time"] = _ratio_figures(pairs, "wall_seconds")
                figures["wilcoxon_p"] = stats.wilcoxon_log(figures["world_time"]["ratios"])
                figures["wall_wilcoxon_p"] = stats.wilcoxon_log(figures["wall_time"]["ratios"])
                tests += [(figures["mcnemar"], "p"), (figures, "wilcoxon_p"), (figures, "wall_wilcoxon_p")]
            entry["systems"][system] = figures
        out.append(entry)
    adjusted = stats.holm([holder[key] for holder, key in tests])
    for (holder, key), value in zip(tests, adjusted):
        holder[key + "_holm"] = value
    return {"base": BASE, "comparisons": len([p for p in adjusted if p is not None]), "points": out}


def _count(values) -> dict:
    out: dict = {}
    for value in values:
        out[value] = out.get(value, 0) + 1
    return dict(sorted(out.items()))


def _f(value, digits: int = 2) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def _ci(interval, digits: int = 2) -> str:
    return "" if not interval else f" [{interval[0]:.{digits}f}, {interval[1]:.{digits}f}]"


def _p(value) -> str:
    return "-" if value is None else ("<0.001" if value < 0.001 else f"{value:.3f}")


def markdown(figures: dict, title: str = "") -> str:
    """Table 1's shape, one block per sweep point."""
    lines = [f"# {title or 'Table 1'}", "",
             "Accuracy: the goal holds in the world at the end. Factors are of mixed's figure; time factors are "
             "the mean ± sd of the per-pair ratio over the pairs where both succeeded. [..]: bootstrap 95% "
             f"intervals. p: McNemar (accuracy) and Wilcoxon on log times, Holm-adjusted over "
             f"{figures['comparisons']} comparisons. Absolute times: means over the runs that succeeded (mixed's row) "
             "and over the pairs where both succeeded (the others' rows, mixed's beside).", ""]
    for entry in figures["points"]:
        if entry["point"]:
            lines += [f"## {entry['point']}", ""]
        lines += ["| system | runs | accuracy | accuracy factor | p | sim. time factor | p "
                  "| sim. time (s), vs mixed's | wall time factor | wall time (s), vs mixed's | outcomes |",
                  "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
        for system, f in entry["systems"].items():
            sim = f["world_seconds_mean"]
            wall = f["wall_seconds_mean"]
            outcomes = ", ".join(f"{k} {v}" for k, v in f["outcomes"].items())
            if system == BASE:
                lines.append(f"| {system} | {f['runs']} | {_f(f['accuracy'])}{_ci(f['accuracy_ci'])} | 1 | | 1 | | "
                             f"{_f(sim[0] if sim else None, 1)} | 1 | {_f(wall[0] if wall else None)} | {outcomes} |")
                continue
            w, t = f["world_time"], f["wall_time"]
            lines.append(
                f"| {system} | {f['runs']} | {_f(f['accuracy'])}{_ci(f['accuracy_ci'])} | "
                f"{_f(f['accuracy_factor'])}{_ci(f['accuracy_factor_ci'])} | {_p(f['mcnemar'].get('p_holm'))} | "
                f"{_f(w['ratio_mean'])} ± {_f(w['ratio_sd'])} (n={w['pairs']}) | {_p(f.get('wilcoxon_p_holm'))} | "
                f"{_f(w['absolute_mean'], 1)} vs {_f(w['base_absolute_mean'], 1)} | "
                f"{_f(t['ratio_mean'])} ± {_f(t['ratio_sd'])} | {_f(t['absolute_mean'])} vs {_f(t['base_absolute_mean'])} "
                f"| {outcomes} |")
        lines.append("")
    return "\n".join(lines)


def write(folder: Path, rows: list[dict], systems: list[str], title: str = "") -> dict:
    """table1.md and table1.json in ``folder``; the figures."""
    figures = table(rows, systems)
    Path(folder, TABLE_MD).write_text(markdown(figures, title) + "\n", encoding="utf-8")
    slim = json.loads(json.dumps(figures))
    for entry in slim["points"]:
        for f in entry["systems"].values():
            for key in ("world_time", "wall_time"):
                if key in f:
                    f[key].pop("ratios", None)
    Path(folder, TABLE_JSON).write_text(json.dumps(slim, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    return figures
