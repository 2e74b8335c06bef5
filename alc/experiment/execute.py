"""One run: one system on one trial, in whatever process it lands in.

``run_one(unit)`` takes a plain dict (it crosses process and machine bounds:
a process pool's or a dask worker's) and returns one row of runs.csv. The worker
draws the trial again from its seed, compiles the scenario into a folder of its
own (a clingo control cannot be pickled; compiled artifacts are cached per
worker, so the systems of one trial that land in the same worker compile it
once), makes the system's agent and a fresh world from the trial's world
sequence, and runs. A run that raises is a row with outcome ``error`` and the
message; a run past the wall budget is ``wall-limit``.
"""

from __future__ import annotations

import atexit
import hashlib
import json
import shutil
import tempfile
import time
import traceback
from collections import OrderedDict
from pathlib import Path

from alc.experiment import maps as maps_module
from alc.experiment.tasks import TaskConfig
from alc.experiment.trials import draw, world_sequence

ERROR, WALL_LIMIT = "error", "wall-limit"
COUNTS = ("actions", "attempts", "looks", "commits", "wrong_commits", "diagnoses", "replans")
WALL = ("wall_seconds", "wall_planning", "wall_diagnosis", "wall_belief", "wall_check")
COLUMNS = ("point", "trial", "system", "map", "task", "success", "believed", "outcome", "world_seconds",
           *WALL, *COUNTS, "initial", "schedule", "message")

_folder: Path | None = None
_artifacts: OrderedDict = OrderedDict()
_maps: dict = {}
CACHE = 16


class WallLimit(Exception):
    """The run's wall budget ran out."""


def _workdir() -> Path:
    global _folder
    if _folder is None:
        _folder = Path(tempfile.mkdtemp(prefix="alc-experiment-"))
        atexit.register(shutil.rmtree, _folder, True)
    return _folder


def world_map(text: str, spec) -> maps_module.Map:
    key = (hashlib.sha256(text.encode()).hexdigest(), str(spec))
    if key not in _maps:
        _maps[key] = maps_module.load(text, spec)
    return _maps[key]


def artifact(world_map: maps_module.Map, trial, calibration_path: str | None):
    """The compiled domain and scenario of a trial, loaded (cached per worker)."""
    from alc import runtime
    from alc.pipeline import compile_files

    key = hashlib.sha256((world_map.text + trial.key() + str(calibration_path)).encode()).hexdigest()[:20]
    if key in _artifacts:
        _artifacts.move_to_end(key)
        return _artifacts[key]
    folder = _workdir() / key
    folder.mkdir(exist_ok=True)
    (folder / "restaurant.al").write_text(world_map.text, encoding="utf-8")
    (folder / "task.al").write_text(trial.scenario, encoding="utf-8")
    calibration = calibration_path
    if trial.calibration is not None:
        merged = {}
        if calibration_path and calibration_path.endswith(".json"):
            merged = json.loads(Path(calibration_path).read_text(encoding="utf-8"))
        merged.setdefault("defaults", {}).update(trial.calibration["defaults"])
        calibration = str(folder / "calibration.json")
        Path(calibration).write_text(json.dumps(merged), encoding="utf-8")
    compiled = compile_files(folder / "restaurant.al", folder / "task.al", calibration)
    (folder / "restaurant.lp").write_text(compiled.domain.text, encoding="utf-8")
    (folder / "task.lp").write_text(compiled.scenario.text, encoding="utf-8")
    (folder / "restaurant.json").write_text(compiled.manifest_text(), encoding="utf-8")
    loaded = runtime.load(folder / "restaurant.json")
    _artifacts[key] = loaded
    while len(_artifacts) > CACHE:
        old, _ = _artifacts.popitem(last=False)
        shutil.rmtree(_workdir() / old, ignore_errors=True)
    return loaded


def _digest(items) -> str:
    return hashlib.sha256("\n".join(sorted(items)).encode()).hexdigest()[:12]


def run_one(unit: dict) -> dict:
    """One system on one trial (see the module docstring): a row of runs.csv."""
    from alc import runtime
    from alc.runtime import make_agent
    from alc.runtime.world import SimulatedWorld

    config = TaskConfig(unit["task_path"], "", (unit["map"],), unit["values"])
    limits, settings = config.values["limits"], config.values["agent"]
    row = {"point": unit["point"], "trial": unit["trial"], "system": unit["system"], "map": str(unit["map"]),
           "task": "", "success": False, "believed": False, "outcome": ERROR, "world_seconds": 0.0,
           **{k: 0.0 for k in WALL}, **{k: 0 for k in COUNTS}, "initial": "", "schedule": "", "message": ""}
    started = time.perf_counter()
    try:
        chosen = world_map(unit["domain"], unit["map"])
        trial = draw(config, chosen, unit["seed"], unit["trial"])
        row["task"] = trial.kind
        row["schedule"] = _digest(f"{a}@{s}" for a, s in trial.events)
        loaded = artifact(chosen, trial, unit.get("calibration"))
        world = SimulatedWorld(loaded, trial.world_config(), seed=world_sequence(unit["seed"], unit["trial"]))
        row["initial"] = _digest([*world.state, *world.statics])
        agent = make_agent(loaded, unit["system"], threshold=settings["threshold"], looks=settings["looks"],
                           attempts=settings["attempts"], time_limit=limits["time_limit"] or None)
        budget = limits["wall"]

        def watch(event) -> None:
            if budget and time.perf_counter() - started > budget:
                raise WallLimit(f"the run took more than its wall budget of {budget:g} s")

        try:
            trace = runtime.run(agent, world, max_steps=limits["max_steps"], on_event=watch)
            row.update(outcome=trace.outcome, message=trace.message, believed=trace.outcome == "reached",
                       success=bool(trace.goal_in_world))
        except WallLimit as error:
            row.update(outcome=WALL_LIMIT, message=str(error), success=_goal(agent, world))
        metrics = agent.metrics
        row.update(world_seconds=round(metrics.world_seconds, 6), wall_planning=metrics.planning_seconds,
                   wall_diagnosis=metrics.diagnosis_seconds, wall_belief=metrics.belief_seconds,
                   wall_check=metrics.check_seconds, **{k: getattr(metrics, k, 0) for k in COUNTS})
    except Exception as error:   # recorded, never dropped: the row says what went wrong
        found = getattr(error, "diagnostics", None)
        found = getattr(found, "items", found)
        if found:       # a compile's or a world's diagnostics: the first says what is wrong
            first = sorted(found, key=lambda d: d.sort_key())[0]
            error = RuntimeError(f"{type(error).__name__}: {first.code} {first.message}")
        last = traceback.extract_tb(error.__traceback__)[-1:]
        where = f" ({Path(last[0].filename).name}:{last[0].lineno})" if last else ""
        row.update(outcome=ERROR, success=False, believed=False,
                   message=f"{type(error).__name__}: {error}{where}".replace("\n", " "))
    row["wall_seconds"] = time.perf_counter() - started
    for key in WALL:
        row[key] = round(row[key], 4)
    return row


def _goal(agent, world) -> bool:
    from alc.runtime.goal import goal_holds

    try:
        return bool(goal_holds(agent.artifact, world.state, world.statics))
    except Exception:
        return False
