"""`alc run`: execute a compiled domain's plan in a world (docs/runtime.md).

Kept apart from alc/cli.py: it reads only the artifact, through alc.runtime,
and never compiles.
"""

from __future__ import annotations

import json
import time
from enum import Enum
from pathlib import Path
from typing import Optional

import typer

# Exit codes beyond the CLI's 0, 1 and 2.
EXIT_TIME_LIMIT = 3


class Policy(str, Enum):
    mixed = "mixed"
    asp = "asp"
    prob = "prob"


class Format(str, Enum):
    text = "text"
    json = "json"


def run_command(
    artifact: Path = typer.Argument(..., help="the manifest (.json) that `alc compile` wrote, with a scenario"),
    world: Optional[Path] = typer.Option(None, "--world", help="a world file (TOML); default: the scenario "
                                         "as the true state, with the calibration's noise"),
    seed: Optional[int] = typer.Option(None, "--seed", min=0,
                                       help="the seed of everything random in the world (default: the "
                                            "world file's, else 0)"),
    policy: Policy = typer.Option(Policy.mixed, "--policy", help="mixed (the paper's), asp (ASP only) or prob (greedy probabilistic)"),
    max_steps: int = typer.Option(60, "--max-steps", min=0, max=100_000, help="the most actions to execute"),
    looks: int = typer.Option(8, "--looks", min=1, max=1000, help="looks per attempt of an action"),
    attempts: int = typer.Option(5, "--attempts", min=1, max=100, help="attempts of an action"),
    horizon: int = typer.Option(40, "--horizon", min=0, max=10_000, help="the longest plan to search for"),
    time_limit: Optional[float] = typer.Option(None, "--time-limit", min=0.001,
                                               help="seconds for each solver call"),
    journal: Optional[Path] = typer.Option(None, "--journal", help="append every event to this file"),
    resume: Optional[Path] = typer.Option(None, "--resume", help="continue the run this journal holds"),
    format: Format = typer.Option(Format.text, "--format"),
) -> None:
    """Execute the scenario's task in a world: plan, act, look, believe, commit,
    explain, replan. Exit 0 when the goal is reached (and holds in the world),
    1 otherwise or on bad input, 3 when a solver call reaches --time-limit."""
    from alc import runtime
    from alc.ast import Span
    from alc.diagnostics import Diagnostics
    from alc.runtime.agent import REACHED, TIME_LIMIT, make_agent
    from alc.runtime.report import describe
    from alc.runtime.run import JournalError
    from alc.runtime.worldfile import WorldError

    def fail(name: str, path: Path, message: str, line: int | None = None) -> None:
        diagnostics = Diagnostics()
        if line is None:
            diagnostics.report(name, None, f"{path}: {message}")
        else:   # located at the start of the line it is about
            diagnostics.report(name, Span(str(path), line, 1, line, 1), message)
        _print(diagnostics.sorted(), {}, format)
        raise typer.Exit(1)

    try:
        manifest = runtime.load(artifact)
        agent = make_agent(manifest, policy.value, looks=looks, attempts=attempts, horizon=horizon,
                           time_limit=time_limit)
        simulated, seed = _world(manifest, world, seed, format)
    except runtime.ManifestError as error:
        fail("invalid-artifact", artifact, str(error))

    def show(event) -> None:
        if format is Format.json:
            typer.echo(json.dumps(event.to_json(), sort_keys=True))
        else:
            line = describe(event)
            if line is not None:
                typer.echo(line)

    header = {"artifact": manifest.name, "scenario": manifest.scenario_program.name if manifest.scenario_program
              else None, "program": manifest.program_sha256, "world": str(world) if world else None,
              "seed": seed}
    started = time.perf_counter()
    try:
        trace = runtime.run(agent, simulated, max_steps=max_steps, on_event=show, journal=journal,
                            resume=resume, header=header)
    except JournalError as error:
        fail("invalid-journal", resume or journal, str(error), error.line)
    except WorldError as error:   # an action or atom the world does not know
        fail("invalid-world-file", world or artifact, str(error))
    except runtime.ManifestError as error:
        fail("invalid-artifact", artifact, str(error))
    if format is Format.text:
        typer.echo(f"  {time.perf_counter() - started:.2f} s of wall time")
    if trace.outcome == TIME_LIMIT:
        raise typer.Exit(EXIT_TIME_LIMIT)
    if trace.outcome != REACHED or trace.goal_in_world is False:
        raise typer.Exit(1)


def _world(manifest, path: Optional[Path], seed: int, format: Format):
    """The simulated world of ``path`` (or of the scenario alone); a world file's
    mistakes are diagnostics with their lines and columns."""
    from alc.diagnostics import Diagnostics
    from alc.runtime.world import SimulatedWorld, WorldError

    if manifest.current_step > 0:
        diagnostics = Diagnostics()
        diagnostics.report("history-in-simulation", None,
                           f"{manifest.scenario_program.name}: its history runs to step {manifest.current_step}, "
                           "and the simulated world starts from the scenario's initial state",
                           help="run a scenario with an initial state and a goal and no history")
        _print(diagnostics.sorted(), {}, format)
        raise typer.Exit(1)
    try:
        if path is None:
            return SimulatedWorld(manifest, None, seed=seed or 0), seed or 0
        world = SimulatedWorld.from_file(manifest, path, seed=seed)
        return world, seed if seed is not None else world.config.seed if world.config.seed is not None else 0
    except WorldError as error:
        items = list(error.diagnostics)
        if not items:
            diagnostics = Diagnostics()
            diagnostics.report("invalid-world-file", None, f"{path or manifest.path.name}: {error}")
            items = diagnostics.sorted()
        sources = {}
        if path is not None:
            try:
                sources[str(path)] = path.read_text(encoding="utf-8")
            except (OSError, UnicodeDecodeError):
                pass
        _print(items, sources, format)
        raise typer.Exit(1)


def _print(items, sources: dict, format: Format) -> None:
    """Diagnostics as every alc command prints them (alc.cli._fail's form)."""
    from alc.diagnostics import dumps, render_all

    if format is Format.json:
        typer.echo(dumps(items))
    else:
        typer.echo(render_all(items, sources), err=True)
        typer.echo(f"alc: {sum(1 for d in items if d.severity == 'error')} error(s)", err=True)
