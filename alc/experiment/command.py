"""`alc experiment`: paired trials of the systems, their table and plots (docs/experiment.md).

    alc experiment DOMAIN --tasks FILE [--trials N] [--seed S] [-o DIR] [--systems mixed,asp,prob]
                   [--jobs N | --dask ADDRESS] [--sweep KEY=V1,V2 ...]
    alc experiment --report DIR

Exit codes: 0 done; 1 a task file's mistakes (located diagnostics) or a results
folder of another experiment; 2 usage, or an optional extra that is missing.
"""

from __future__ import annotations

import itertools
import json
import os
import platform
import sys
import time
from pathlib import Path
from typing import List, Optional

import typer

SYSTEMS = ("mixed", "asp", "prob")


def experiment_command(
    domain: Optional[Path] = typer.Argument(None, help="the AL domain (its map is the paper's)"),
    tasks: Optional[Path] = typer.Option(None, "--tasks", help="the task file (TOML)"),
    trials: int = typer.Option(20, "--trials", min=1, max=1_000_000, help="trials per sweep point"),
    seed: int = typer.Option(1, "--seed", min=0, help="the experiment's seed"),
    output: Path = typer.Option(Path("results/experiment"), "-o", "--output", help="the results folder"),
    systems: str = typer.Option(",".join(SYSTEMS), "--systems", help="comma-separated: mixed, asp, prob"),
    jobs: Optional[int] = typer.Option(None, "--jobs", min=1, help="local worker processes (default: one per core)"),
    dask: Optional[str] = typer.Option(None, "--dask", help="a dask.distributed scheduler's address"),
    sweep: List[str] = typer.Option([], "--sweep", help="KEY=V1,V2,..: run every value (several: a grid)"),
    report: Optional[Path] = typer.Option(None, "--report", help="write the table and plots of a results folder"),
) -> None:
    """Run paired trials of mixed, asp and prob on tasks drawn from a task file;
    write runs.csv, config.json, table1.md/json and plots."""
    import hashlib

    from alc.experiment import store

    if report is not None:
        try:
            config = store.read_config(report)
            rows = store.read_runs(report)
        except store.StoreError as error:
            _usage(str(error), 1)
        _report(report, rows, config)
        return
    if domain is None or tasks is None:
        _usage("give a DOMAIN and --tasks FILE (or --report DIR)")
    chosen = [s.strip() for s in systems.split(",") if s.strip()]
    unknown = [s for s in chosen if s not in SYSTEMS]
    if unknown or not chosen:
        _usage(f"unknown system(s) {', '.join(unknown)}: --systems takes {', '.join(SYSTEMS)}")
    if "mixed" not in chosen:
        _usage("the table compares every system with mixed: --systems must include mixed")
    config, points, units, manifest_sha, domain_text = _prepare(domain, tasks, trials, seed, chosen, sweep)
    output.mkdir(parents=True, exist_ok=True)
    record = {"alc": _version("alc"), "clingo": _version("clingo"), "numpy": _version("numpy"),
              "python": platform.python_version(), "domain": str(domain),
              "domain_sha256": hashlib.sha256(domain_text.encode()).hexdigest(), "manifest_sha256": manifest_sha,
              "task_file": str(tasks), "task_sha256": hashlib.sha256(config.text.encode()).hexdigest(),
              "task_text": config.text, "seed": seed, "trials": trials, "systems": chosen,
              "points": [label for label, _ in points], "sweep": list(sweep),
              "seeds": f"trial i: numpy SeedSequence({seed}).spawn(n)[i]; draw (i, 0), world (i, 1)",
              "command": sys.argv, "started": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
              "workers": f"dask {dask}" if dask else f"{jobs or os.cpu_count()} processes"}
    try:
        store.check_config(output, record)
        rows = store.read_runs(output)
    except store.StoreError as error:
        _usage(str(error), 1)
    finished = store.done(rows)
    todo = [u for u in units if (u["point"], u["trial"], u["system"]) not in finished]
    if len(todo) < len(units):
        typer.echo(f"alc: {len(units) - len(todo)} of {len(units)} runs are in {output / store.RUNS} already",
                   err=True)
    appender = store.Appender(output)
    started = time.perf_counter()
    try:
        for row in _progress(_execute(todo, jobs, dask), len(todo)):
            appender.add(row)
            rows.append(row)
    except KeyboardInterrupt:
        typer.echo(f"alc: interrupted; {output / store.RUNS} holds every finished run (a rerun resumes)", err=True)
        raise typer.Exit(130)
    finally:
        appender.close()
    typer.echo(f"{len(todo)} runs in {time.perf_counter() - started:.1f} s of wall time", err=True)
    _report(output, [r for r in rows if (r["point"], r["trial"], r["system"]) in
                     {(u["point"], u["trial"], u["system"]) for u in units}], record)


def _usage(message: str, code: int = 2) -> None:
    typer.echo(f"alc: {message}", err=True)
    raise typer.Exit(code)


def _version(name: str) -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(name)
    except PackageNotFoundError:
        return "unknown"


def _sweep_values(item: str) -> tuple[str, list]:
    from alc.experiment import tasks as tasks_module

    tomllib = _toml_reader()
    if tomllib is None:  # pragma: no cover
        raise ValueError("no TOML reader")
    key, _, text = item.partition("=")
    dotted = tasks_module.resolve(key.strip())
    if not text or dotted is None:
        raise ValueError(f"--sweep {item!r}: KEY=V1,V2,.. with a key of the task file (e.g. sensing.p_seen_if_true, "
                         "threshold, maps)")
    values = []
    for raw in text.split(","):
        raw = raw.strip()
        try:
            value = tomllib.loads(f"v = {raw}")["v"]
        except tomllib.TOMLDecodeError:
            value = raw
        if dotted == "maps":
            if value != "paper" and (not isinstance(value, int) or value <= 5):
                raise ValueError(f"--sweep {item!r}: `{raw}` is no map (\"paper\" or a number of areas)")
        else:
            table, name = dotted.split(".")
            kind = tasks_module.SCHEMA[table][name][0]
            problem = tasks_module.check_value(kind, value)
            if problem:
                raise ValueError(f"--sweep {item!r}: `{raw}` {problem}")
        values.append(value)
    return dotted, values


def _prepare(domain: Path, tasks_path: Path, trials: int, seed: int, systems: list[str], sweep: list[str]):
    import hashlib

    from alc.diagnostics import CompileFailed, render_all
    from alc.experiment import maps, tasks as tasks_module
    from alc.pipeline import compile_files
    from alc.schema import find_calibration

    try:
        config = tasks_module.read(tasks_path)
    except tasks_module.TaskError as error:
        typer.echo(render_all(error.diagnostics, error.sources), err=True)
        raise typer.Exit(1)
    try:
        domain_text = domain.read_text(encoding="utf-8")
        compiled = compile_files(domain)
    except (OSError, UnicodeDecodeError) as error:
        _usage(f"cannot read {domain}: {error}")
    except CompileFailed as error:
        typer.echo(render_all(error.diagnostics.sorted() if hasattr(error.diagnostics, "sorted")
                              else error.diagnostics, error.sources), err=True)
        raise typer.Exit(1)
    manifest_sha = hashlib.sha256(compiled.manifest_text().encode()).hexdigest()
    try:
        grid = [_sweep_values(item) for item in sweep]
    except ValueError as error:
        _usage(str(error))
    if len(config.maps) > 1 and all(key != "maps" for key, _ in grid):
        grid.insert(0, ("maps", list(config.maps)))
    points = []
    for combination in itertools.product(*[[(key, v) for v in values] for key, values in grid]):
        label = ",".join(f"{key}={value}" for key, value in combination)
        points.append((label, config.with_values(dict(combination))))
    problems = []
    for _, point in points:
        for spec in point.maps:
            chosen = maps.load(domain_text, spec)
            problems += tasks_module.check_map(point, chosen.of("area"), chosen.has_defaults,
                                               "paper's map" if spec == "paper" else f"of {spec} areas")
    if problems:
        typer.echo(render_all(list(dict.fromkeys(problems)), {config.path: config.text}), err=True)
        raise typer.Exit(1)
    calibration = find_calibration(domain)
    units = [{"point": label, "trial": i, "system": system, "map": point.maps[0], "values": point.values,
              "domain": domain_text, "seed": seed, "task_path": config.path,
              "calibration": str(calibration) if calibration else None}
             for label, point in points for i in range(trials) for system in systems]
    return config, points, units, manifest_sha, domain_text


def _execute(units: list[dict], jobs: int | None, dask: str | None):
    """The rows of ``units`` as each run finishes: in a local process pool, or on a
    dask.distributed cluster."""
    from alc.experiment.execute import run_one

    if not units:
        return
    if dask is not None:
        try:
            from distributed import Client, as_completed
        except ImportError:
            _usage("--dask needs dask.distributed: pip install 'alc[distributed]' (or -e '.[distributed]')")
        client = Client(dask)
        try:
            futures = [client.submit(run_one, unit, pure=False) for unit in units]
            for future in as_completed(futures):
                yield future.result()
        finally:
            client.close()
        return
    workers = jobs or os.cpu_count() or 1
    if workers == 1:
        for unit in units:
            yield run_one(unit)
        return
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    # spawn: a clean interpreter per worker, whatever threads the parent runs (the progress bar's)
    with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = [pool.submit(run_one, unit) for unit in units]
        try:
            for future in as_completed(futures):
                yield future.result()
        except BaseException:
            for future in futures:
                future.cancel()
            raise


def _progress(rows, total: int):
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

    console = Console(stderr=True)
    columns = [TextColumn("runs"), BarColumn(), MofNCompleteColumn(),
               TextColumn("{task.fields[rate]}"), TextColumn("left"), TimeRemainingColumn()]
    started = time.perf_counter()
    with Progress(*columns, console=console, disable=not console.is_terminal) as progress:
        task = progress.add_task("runs", total=total, rate="")
        for done, row in enumerate(rows, 1):
            rate = done / max(1e-9, time.perf_counter() - started)
            progress.update(task, advance=1, rate=f"{rate * 60:.1f}/min")
            yield row


def _report(folder: Path, rows: list[dict], config: dict) -> None:
    from alc.experiment import plots, report
    from alc.experiment.stats import MissingExtra

    if not rows:
        _usage(f"{folder} has no runs to report", 1)
    systems = [s for s in config.get("systems", SYSTEMS) if any(r["system"] == s for r in rows)]
    title = f"Table 1: {Path(config.get('task_file', '')).name}, {config.get('trials')} trials, seed {config.get('seed')}"
    try:
        figures = report.write(folder, rows, systems, title)
    except MissingExtra as error:
        _usage(f"runs.csv is written; table1.md/json need scipy (McNemar, Wilcoxon) and the plots "
               f"matplotlib: {error}")
    typer.echo(Path(folder, report.TABLE_MD).read_text(encoding="utf-8"))
    try:
        written = plots.write(folder, figures, [s.split("=")[0] for s in config.get("sweep", [])])
        typer.echo("wrote " + ", ".join(str(p) for p in written), err=True)
    except MissingExtra as error:
        _usage(f"table1.md/json are written; the plots need matplotlib: {error}")


def _toml_reader():
    """tomllib (tomli before Python 3.11), or None; imported by --sweep alone."""
    try:
        import tomllib
    except ImportError:  # pragma: no cover - Python 3.10
        try:
            import tomli as tomllib
        except ImportError:
            return None
    return tomllib
