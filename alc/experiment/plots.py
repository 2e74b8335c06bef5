"""The experiment's plots as PNG (matplotlib with the Agg backend, imported here only).

    accuracy.png      accuracy per system with its bootstrap 95% interval, per point
    time_ratios.png   the per-pair ratios of simulated time against mixed (log scale)
    sweep.png         for a sweep: accuracy and time factor against the swept value
"""

from __future__ import annotations

from pathlib import Path

from alc.experiment.stats import MissingExtra


def _pyplot():
    try:
        import matplotlib
    except ImportError:
        raise MissingExtra("matplotlib") from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def write(folder: Path, figures: dict, sweep_keys: list[str]) -> list[Path]:
    plt = _pyplot()
    written = []
    points = figures["points"]
    fig, ax = plt.subplots(figsize=(max(4, 1.6 * len(points) * 1.5), 3.2))
    systems = list(dict.fromkeys(s for p in points for s in p["systems"]))
    width = 0.8 / max(1, len(systems))
    for k, system in enumerate(systems):
        xs, ys, low, high = [], [], [], []
        for i, entry in enumerate(points):
            f = entry["systems"].get(system)
            if f is None:
                continue
            xs.append(i + k * width)
            ys.append(f["accuracy"])
            ci = f["accuracy_ci"] or (f["accuracy"], f["accuracy"])
            low.append(f["accuracy"] - ci[0])
            high.append(ci[1] - f["accuracy"])
        ax.bar(xs, ys, width, yerr=[low, high], capsize=3, label=system, color=f"C{k}")
    ax.set_xticks([i + width * (len(systems) - 1) / 2 for i in range(len(points))])
    ax.set_xticklabels([p["point"] or "all" for p in points], fontsize=7)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("accuracy")
    ax.legend(fontsize=7)
    fig.tight_layout()
    written.append(_save(fig, plt, Path(folder, "accuracy.png")))

    fig, ax = plt.subplots(figsize=(5, 3.2))
    data, labels = [], []
    for entry in points:
        for system, f in entry["systems"].items():
            ratios = f.get("world_time", {}).get("ratios")
            if ratios:
                data.append(ratios)
                labels.append(f"{system} {entry['point']}".strip())
    if data:
        ax.boxplot(data)
        ax.set_xticks(range(1, len(labels) + 1))
        ax.set_xticklabels(labels, fontsize=7, rotation=20)
        ax.set_yscale("log")
        ax.axhline(1.0, color="grey", linewidth=0.8)
    ax.set_ylabel("simulated time / mixed's (per pair)")
    fig.tight_layout()
    written.append(_save(fig, plt, Path(folder, "time_ratios.png")))

    if sweep_keys and len(points) > 1:
        fig, (left, right) = plt.subplots(1, 2, figsize=(8, 3.2))
        for k, system in enumerate(systems):     # one colour per system in both panels
            xs = [p["point"] for p in points if system in p["systems"]]
            left.plot(xs, [p["systems"][system]["accuracy"] for p in points if system in p["systems"]],
                      marker="o", label=system, color=f"C{k}")
            if system != "mixed":
                right.plot(xs, [p["systems"][system]["world_time"]["ratio_mean"] or float("nan")
                                for p in points if system in p["systems"]], marker="o", label=system,
                           color=f"C{k}")
        for ax, label in ((left, "accuracy"), (right, "sim. time factor")):
            ax.set_ylabel(label)
            ax.tick_params(axis="x", labelrotation=30, labelsize=6)
            ax.legend(fontsize=7)
        fig.suptitle(", ".join(sweep_keys), fontsize=8)
        fig.tight_layout()
        written.append(_save(fig, plt, Path(folder, "sweep.png")))
    return written


def _save(fig, plt, path: Path) -> Path:
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
