"""An experiment's folder: runs.csv, appended row by row, and config.json.

Each row is written and flushed as its run finishes, so an interrupted
experiment loses nothing, and a rerun into the same folder skips the
(point, trial, system) runs that are there. config.json records what the rows
are of (versions, the manifest's sha256, the task file, seeds, the command);
a rerun with another task file, domain, seed or sweep is refused; one with more
trials or another system adds its runs (trial i is drawn from the seed alone, so
they pair with those there).
"""

from __future__ import annotations

import csv
import json
import os
from pathlib import Path

from alc.errors import AlcError
from alc.experiment.execute import COLUMNS, COUNTS

RUNS, CONFIG = "runs.csv", "config.json"
# what must agree for a rerun to add to the same folder
# (more trials and more systems may be added: a trial's draw depends on the seed only)
SAME = ("task_sha256", "domain_sha256", "manifest_sha256", "seed", "points")


class StoreError(AlcError):
    """A results folder that belongs to another experiment, or a malformed runs.csv."""


def read_runs(folder: Path) -> list[dict]:
    """The rows of runs.csv, typed (bools, ints, floats); [] if there is none."""
    path = Path(folder) / RUNS
    if not path.exists():
        return []
    with open(path, newline="", encoding="utf-8") as handle:
        reader = csv.DictReader(handle)
        if reader.fieldnames is not None and tuple(reader.fieldnames) != COLUMNS:
            raise StoreError(f"{path}: its columns are not those of this alc's runs.csv")
        rows = []
        for row in reader:
            if None in row or any(v is None for v in row.values()):
                continue            # a line cut short by a crash
            rows.append(_typed(row))
        return rows


def _typed(row: dict) -> dict:
    out = dict(row)
    out["trial"] = int(row["trial"])
    for key in ("success", "believed"):
        out[key] = row[key] == "True"
    for key in COUNTS:
        out[key] = int(row[key])
    for key in COLUMNS:
        if key == "world_seconds" or key.startswith("wall_"):
            out[key] = float(row[key])
    return out


def done(rows: list[dict]) -> set[tuple]:
    return {(r["point"], r["trial"], r["system"]) for r in rows}


class Appender:
    """runs.csv opened for appending; ``add(row)`` writes, flushes and syncs."""

    def __init__(self, folder: Path):
        path = Path(folder) / RUNS
        fresh = not path.exists() or path.stat().st_size == 0
        if not fresh:
            with open(path, "rb+") as handle:        # drop a last line cut short by a crash
                data = handle.read()
                if data and not data.endswith(b"\n"):
                    handle.truncate(data.rfind(b"\n") + 1)
        self.handle = open(path, "a", newline="", encoding="utf-8")
        self.writer = csv.DictWriter(self.handle, fieldnames=COLUMNS)
        if fresh:
            self.writer.writeheader()

    def add(self, row: dict) -> None:
        self.writer.writerow(row)
        self.handle.flush()
        os.fsync(self.handle.fileno())

    def close(self) -> None:
        self.handle.close()


def check_config(folder: Path, config: dict) -> None:
    """Write config.json, or check that the one there is of the same experiment."""
    path = Path(folder) / CONFIG
    if path.exists():
        try:
            old = json.loads(path.read_text(encoding="utf-8"))
        except json.JSONDecodeError:
            raise StoreError(f"{path} is not JSON") from None
        differs = [k for k in SAME if old.get(k) != config.get(k)]
        if differs:
            raise StoreError(f"{folder} holds another experiment's results (its {', '.join(differs)} differ): "
                             "use another -o folder")
        config = {**config, "first_started": old.get("first_started", old.get("started"))}
        config["trials"] = max(int(old.get("trials", 0)), int(config["trials"]))
        config["systems"] = list(dict.fromkeys([*old.get("systems", []), *config["systems"]]))
    path.write_text(json.dumps(config, indent=2, sort_keys=True) + "\n", encoding="utf-8")


def read_config(folder: Path) -> dict:
    path = Path(folder) / CONFIG
    if not path.exists():
        raise StoreError(f"{folder} has no {CONFIG}: not an experiment's folder")
    return json.loads(path.read_text(encoding="utf-8"))
