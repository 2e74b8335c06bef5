"""`alc experiment`: the task file's diagnostics, paired and reproducible trials,
the statistics against a hand computation, runs.csv's resume, and the same
runs on a process pool and on a dask LocalCluster."""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from alc.cli import app
from alc.experiment import maps, stats, tasks, trials
from alc.experiment.execute import WALL

from helpers import RESTAURANT, ROOT

TABLE1 = ROOT / "domains" / "restaurant" / "experiments"
# Two-action deliveries (a1 to a2) with no motion error: the smallest real runs.
TINY = """\
[tasks]
deliver = 1
seat = 0
[start]
robot = ["a1"]
[deliver]
to = ["a2"]
[motion]
p_fail = 0.0
[exogenous]
move_person = 0.05
[limits]
max_steps = 12
wall = 120
"""


def codes(text: str) -> list[tuple[str, int, int]]:
    with pytest.raises(tasks.TaskError) as caught:
        tasks.parse(text, "t.toml")
    return [(d.code, d.span.line, d.span.column) for d in caught.value.diagnostics]


# --- the task file --------------------------------------------------------------------

def test_the_shipped_task_files_read():
    for name in ("table1.toml", "sizes.toml"):
        config = tasks.read(TABLE1 / name)
        assert config.values["tasks"]["deliver"] == 1.0
    assert tasks.read(TABLE1 / "sizes.toml").maps == (100, 1000)


def test_task_file_mistakes_are_located():
    assert codes("[tasks]\ndelivr = 1\n") == [("R302", 2, 1)]
    assert codes("colour = 1\n") == [("R302", 1, 1)]
    assert codes("[sensing]\np_seen_if_true = 1.5\n") == [("R304", 2, 18)]
    assert codes("[agent]\nlooks = \"many\"\n") == [("R303", 2, 9)]
    assert codes("maps = [\"paper\", 3]\n") == [("R304", 1, 18)]
    assert codes("[tasks\n") [0][0] == "R301"
    assert codes("[tasks]\nseat.x = 1\n")[0][:2] == ("R301", 2)
    assert codes("[tasks]\ndeliver = 0\nseat = 0\n") == [("R304", 1, 1)]


def test_areas_the_map_lacks_are_located():
    config = tasks.parse("[start]\nrobot = [\"a9\"]\n", "t.toml")
    paper = maps.load(RESTAURANT.read_text(), "paper")
    found = tasks.check_map(config, paper.of("area"), paper.has_defaults, "paper's map")
    assert [(d.code, d.span.line, d.span.column) for d in found] == [("R304", 2, 9)]
    generated = maps.load(RESTAURANT.read_text(), 12)
    fetch = tasks.parse("[tasks]\nfetch = 1\n", "t.toml")
    assert [d.code for d in tasks.check_map(fetch, generated.of("area"), generated.has_defaults, "12")] == ["R304"]


def test_bad_task_file_exits_1_with_the_location(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("[limits]\nmax_step = 3\n")
    result = CliRunner().invoke(app, ["experiment", str(RESTAURANT), "--tasks", str(path), "-o", str(tmp_path / "o")])
    assert result.exit_code == 1
    assert "bad.toml:2:1: R302" in result.output


# --- seeds and trials ------------------------------------------------------------------

def test_trial_sequences_are_the_children_spawn_gives():
    spawned = np.random.SeedSequence(1).spawn(5)
    for i in range(5):
        assert (trials.sequence(1, i).generate_state(4) == spawned[i].generate_state(4)).all()


def test_a_trial_is_a_function_of_seed_and_index():
    config = tasks.read(TABLE1 / "table1.toml")
    paper = maps.load(RESTAURANT.read_text(), "paper")
    drawn = [trials.draw(config, paper, 1, i) for i in range(30)]
    assert drawn == [trials.draw(config, paper, 1, i) for i in range(30)]
    assert {t.kind for t in drawn} == {"deliver", "seat"}
    assert len({t.scenario for t in drawn}) > 20
    assert trials.draw(config, paper, 2, 0) != drawn[0]


# --- statistics against a hand computation ---------------------------------------------------

def test_holm_by_hand():
    adjusted = stats.holm([0.01, 0.04, 0.03, None])
    assert adjusted[:3] == pytest.approx([0.03, 0.06, 0.06]) and adjusted[3] is None


def test_mcnemar_and_wilcoxon_by_hand():
    pytest.importorskip("scipy")
    # 5 pairs where only the first succeeded, 1 where only the second: p = 2 (1 + 6) / 2^6
    first = [True] * 5 + [False] + [True] * 3
    second = [False] * 5 + [True] + [True] * 3
    assert stats.mcnemar(first, second) == {"only_first": 5, "only_second": 1, "p": pytest.approx(14 / 64)}
    assert stats.mcnemar([True, False], [True, False])["p"] == 1.0
    # log ratios 1, 2, 3, 4, -0.5: W- = 1 (rank 1); exact two-sided p = 2 * 2 / 2^5
    assert stats.wilcoxon_log(np.exp([1, 2, 3, 4, -0.5])) == pytest.approx(0.125)
    assert stats.wilcoxon_log([1.0, 1.0]) == 1.0 and stats.wilcoxon_log([]) is None


def test_the_table_of_a_small_fixed_set_of_runs():
    pytest.importorskip("scipy")
    from alc.experiment import report

    def row(trial, system, success, seconds):
        return {"point": "", "trial": trial, "system": system, "success": success, "outcome": "reached",
                "world_seconds": seconds, "wall_seconds": 1.0}

    rows = [row(0, "mixed", True, 10), row(0, "asp", True, 20),
            row(1, "mixed", True, 10), row(1, "asp", False, 5),
            row(2, "mixed", True, 20), row(2, "asp", True, 10),
            row(3, "mixed", False, 30), row(3, "asp", False, 30)]
    figures = report.table(rows, ["mixed", "asp"])["points"][0]["systems"]
    assert figures["mixed"]["accuracy"] == 0.75 and figures["asp"]["accuracy"] == 0.5
    asp = figures["asp"]
    assert asp["accuracy_factor"] == pytest.approx(0.5 / 0.75)
    assert asp["mcnemar"]["only_first"] == 1 and asp["mcnemar"]["only_second"] == 0
    assert asp["mcnemar"]["p"] == 1.0
    time = asp["world_time"]            # pairs 0 and 2, where both succeeded: ratios 2 and 0.5
    assert time["pairs"] == 2
    assert time["ratio_mean"] == pytest.approx(1.25)
    assert time["ratio_sd"] == pytest.approx(math.sqrt(2 * 0.75 ** 2))
    low, high = asp["accuracy_ci"]
    assert 0 <= low <= 0.5 <= high <= 1


# --- a CI-sized experiment -----------------------------------------------------------------

def timeless(path: Path) -> list[dict]:
    with open(path, newline="") as handle:
        rows = [{k: v for k, v in r.items() if k not in WALL} for r in csv.DictReader(handle)]
    return sorted(rows, key=lambda r: (r["point"], int(r["trial"]), r["system"]))


@pytest.fixture(scope="module")
def tiny(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("tasks") / "tiny.toml"
    path.write_text(TINY)
    return path


@pytest.fixture(scope="module")
def ci_run(tiny, tmp_path_factory) -> Path:
    pytest.importorskip("scipy")
    pytest.importorskip("matplotlib")
    out = tmp_path_factory.mktemp("ci") / "results"
    result = CliRunner().invoke(app, ["experiment", str(RESTAURANT), "--tasks", str(tiny), "--trials", "20",
                                      "--seed", "3", "--systems", "mixed,asp", "--jobs", "2", "-o", str(out)])
    assert result.exit_code == 0, result.output
    return out


def test_the_ci_run_writes_every_file(ci_run):
    for name in ("runs.csv", "config.json", "table1.md", "table1.json", "accuracy.png", "time_ratios.png"):
        assert (ci_run / name).stat().st_size > 0, name
    config = json.loads((ci_run / "config.json").read_text())
    assert config["seed"] == 3 and config["trials"] == 20 and config["systems"] == ["mixed", "asp"]
    assert len(config["manifest_sha256"]) == 64 and config["clingo"] != "unknown"
    rows = timeless(ci_run / "runs.csv")
    assert len(rows) == 40
    assert all(r["outcome"] != "error" for r in rows), [r["message"] for r in rows if r["outcome"] == "error"]
    table = json.loads((ci_run / "table1.json").read_text())
    assert table["points"][0]["systems"]["mixed"]["runs"] == 20
    assert "| asp | 20 |" in (ci_run / "table1.md").read_text()


def test_the_systems_of_a_trial_are_paired(ci_run):
    rows = timeless(ci_run / "runs.csv")
    by_trial: dict = {}
    for r in rows:
        by_trial.setdefault(r["trial"], []).append((r["initial"], r["schedule"], r["task"]))
    assert len(by_trial) == 20
    assert all(len(set(v)) == 1 and len(v) == 2 for v in by_trial.values())
    assert len({v[0][1] for v in by_trial.values()}) > 1      # the schedules differ between trials


def test_one_seed_same_rows_whatever_the_workers_and_a_rerun_resumes(ci_run, tiny, tmp_path):
    out = tmp_path / "again"
    args = ["experiment", str(RESTAURANT), "--tasks", str(tiny), "--trials", "2", "--seed", "3",
            "--systems", "mixed,asp", "--jobs", "1", "-o", str(out)]
    assert CliRunner().invoke(app, args).exit_code == 0
    first = [r for r in timeless(ci_run / "runs.csv") if int(r["trial"]) < 2]
    assert timeless(out / "runs.csv") == first
    # cut the last run off, as a crash would (half a line), and run again: only it is done again
    lines = (out / "runs.csv").read_text().splitlines(keepends=True)
    (out / "runs.csv").write_text("".join(lines[:-1]) + lines[-1][:10])
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0
    assert "3 of 4 runs are in" in result.output
    assert timeless(out / "runs.csv") == first
    other = CliRunner().invoke(app, args[:-4] + ["--seed", "4", "-o", str(out)])
    assert other.exit_code == 1 and "another experiment" in other.output


def test_a_dask_cluster_gives_the_pool_s_rows(ci_run, tiny, tmp_path):
    pytest.importorskip("distributed")
    from distributed import LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        out = tmp_path / "dask"
        result = CliRunner().invoke(app, ["experiment", str(RESTAURANT), "--tasks", str(tiny), "--trials", "2",
                                          "--seed", "3", "--systems", "mixed,asp", "--dask",
                                          cluster.scheduler_address, "-o", str(out)])
        assert result.exit_code == 0, result.output
    assert timeless(out / "runs.csv") == [r for r in timeless(ci_run / "runs.csv") if int(r["trial"]) < 2]


def test_report_again_from_stored_results(ci_run):
    before = (ci_run / "table1.json").read_text()
    result = CliRunner().invoke(app, ["experiment", "--report", str(ci_run)])
    assert result.exit_code == 0, result.output
    assert (ci_run / "table1.json").read_text() == before


def test_a_run_that_fails_is_a_row_with_its_message():
    from alc.experiment.execute import run_one

    config = tasks.parse(TINY, "tiny.toml")
    row = run_one({"point": "", "trial": 0, "system": "mixed", "map": "paper", "values": config.values,
                   "domain": RESTAURANT.read_text().replace("laws", "laws\n  nonsense(", 1), "seed": 1,
                   "task_path": "tiny.toml"})
    assert row["outcome"] == "error" and "CompileFailed: S" in row["message"] and row["success"] is False


def test_prob_runs_paired_with_the_others():
    from alc.experiment.execute import run_one

    config = tasks.parse(TINY, "tiny.toml")
    rows = [run_one({"point": "", "trial": 1, "system": system, "map": "paper", "values": config.values,
                     "domain": RESTAURANT.read_text(), "seed": 3, "task_path": "tiny.toml"})
            for system in ("prob", "asp")]
    assert rows[0]["outcome"] != "error", rows[0]["message"]
    assert rows[0]["initial"] == rows[1]["initial"] and rows[0]["schedule"] == rows[1]["schedule"]


def test_sweep_values_are_checked_like_the_file():
    from alc.experiment.command import _sweep_values

    assert _sweep_values("sensing.p_seen_if_true=0.95,0.9") == ("sensing.p_seen_if_true", [0.95, 0.9])
    assert _sweep_values("threshold=0.7,0.85") == ("agent.threshold", [0.7, 0.85])
    assert _sweep_values("maps=paper,100") == ("maps", ["paper", 100])
    for bad in ("threshold=1.5", "colour=1,2", "maps=3", "looks=many"):
        with pytest.raises(ValueError):
            _sweep_values(bad)
    result = CliRunner().invoke(app, ["experiment", str(RESTAURANT), "--tasks", str(TABLE1 / "table1.toml"),
                                      "--sweep", "threshold=2", "-o", "unused"])
    assert result.exit_code == 2 and "not a probability" in result.output


def test_without_scipy_the_command_names_the_extra(ci_run, monkeypatch):
    def missing():
        raise stats.MissingExtra("scipy")

    monkeypatch.setattr(stats, "scipy_stats", missing)
    result = CliRunner().invoke(app, ["experiment", "--report", str(ci_run)])
    assert result.exit_code == 2
    assert "alc[experiment]" in result.output and "scipy" in result.output
