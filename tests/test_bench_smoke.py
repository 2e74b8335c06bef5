"""The benchmarks run: each with --quick, in a subprocess, exits 0 and prints its
figures. (They are benchmarks, not timed tests: nothing here checks a target.)"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
NUMBER = r"\d+\.\d+"


def run_quick(module: str) -> str:
    result = subprocess.run([sys.executable, "-m", module, "--quick"], capture_output=True, text=True,
                            timeout=60, cwd=ROOT)
    assert result.returncode == 0, f"{module} --quick failed:\n{result.stdout}\n{result.stderr}"
    return result.stdout


def test_bench_compile_quick():
    out = run_quick("bench.bench_compile")
    for laws in (100, 300):
        assert f"laws={laws} " in out
    for stage in ("read", "parse", "check", "lower", "render", "total", "floor"):
        assert re.search(rf"^\s+{stage}\s+{NUMBER} s", out, re.M), f"no {stage} figure:\n{out}"
    assert re.search(rf"total/floor = {NUMBER}x", out)
    assert "scaling 100 -> 300 laws" in out


def test_bench_plan_quick():
    out = run_quick("bench.bench_plan")
    for name in ("restaurant/return_dish", "blocks/tower5_reverse"):
        assert re.search(rf"^{re.escape(name)}: plan length \d+ on every side", out, re.M), out
    for label in ("alc plan()", "alc program, same loop", "hand-written"):
        assert re.search(rf"^\s+{re.escape(label)}\s+{NUMBER}\s+{NUMBER}", out, re.M), f"no {label}:\n{out}"
    assert len(re.findall(rf"ratio alc/hand = {NUMBER}x wall, {NUMBER}x cpu", out)) == 2
    assert "worst ratio alc/hand" in out


def test_bench_world_quick():
    out = run_quick("bench.bench_world")
    for name in ("restaurant", "restaurant_gen 10 areas"):
        assert re.search(rf"^{name}\s+{NUMBER}\s+{NUMBER}\s+{NUMBER}$", out, re.M), out


@pytest.mark.parametrize("n_laws", [7, 120])
def test_generated_domain_has_the_laws_asked_for(n_laws, tmp_path):
    from alc.pipeline import compile_files
    from bench.gen import count_laws, domain

    text = domain(n_laws)
    assert count_laws(text) == n_laws
    assert domain(n_laws) == text  # the same text for the same arguments
    path = tmp_path / "generated.al"
    path.write_text(text, encoding="utf-8")
    model = compile_files(path).model  # raises CompileFailed on any error
    laws = len(model.statics) + len(model.constraints) + len(model.causal_laws) + len(model.impossibles)
    assert laws == n_laws


def test_hand_written_blocks_facts_follow_the_scenario():
    from bench.bench_plan import scenario_facts

    facts = scenario_facts(ROOT / "domains" / "blocks" / "tower5_reverse.al")
    assert "block(b1)." in facts and "block(b5)." in facts
    assert "init(on(b1,b2))." in facts and "init(on(b5,tab))." in facts
    assert "goal(on(b1,tab))." in facts and "goal(on(b5,b4))." in facts


def test_a_benchmark_reports_as_json_and_the_table_is_made_from_reports(tmp_path):
    result = subprocess.run([sys.executable, "-m", "bench.bench_world", "--quick", "--json"],
                            capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert result.returncode == 0, result.stderr
    import json

    report = json.loads(result.stdout)   # the report alone on stdout
    assert report["format"] == "alc-bench 1" and report["benchmark"] == "bench_world" and report["quick"]
    assert {"commit", "python", "libraries", "cores", "load", "load_after"} <= set(report["provenance"])
    assert report["figures"] and all(f["value"] > 0 for f in report["figures"])
    kept = tmp_path / "bench_world.json"
    kept.write_text(result.stdout, encoding="utf-8")
    failed = tmp_path / "bench_x.json"
    failed.write_text(json.dumps({"benchmark": "bench_x", "command": "x", "failed": "boom", "figures": [],
                                  "provenance": {}}), encoding="utf-8")
    table = subprocess.run([sys.executable, "-m", "bench.table", "--from", str(kept), str(failed)],
                           capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert table.returncode == 1   # a failed benchmark fails the run
    rows = [line for line in table.stdout.splitlines() if line.startswith("| ")]
    assert rows[0] == "| target | figure | value | met | command | commit |"
    assert any("restaurant, a transition after the first" in r for r in rows)
    assert any("failed: boom" in r for r in rows)


def test_interleave_alternates_the_order_of_the_sides():
    from bench import harness

    order = []
    harness.interleave({"a": lambda: order.append("a"), "b": lambda: order.append("b")}, 3)
    assert order == ["a", "b", "b", "a", "a", "b"]


def test_bench_suite_on_a_small_instance(tmp_path):
    from bench.suite.generate import jugs

    scenario, results = tmp_path / "jugs_3_5.al", tmp_path / "suite.json"
    scenario.write_text(jugs((3, 5), {2: 4}), encoding="utf-8")
    result = subprocess.run([sys.executable, "bench/bench_suite.py", "--instance", "jugs", str(scenario),
                             "--repeats", "2", "--stats", "--json", str(results)],
                            capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert result.returncode == 0, f"bench_suite failed:\n{result.stdout}\n{result.stderr}"
    assert re.search(rf"^jugs_3_5\s+\d+\s+6\s+{NUMBER}\s+{NUMBER}\s+{NUMBER}x", result.stdout, re.M), result.stdout
    assert re.search(rf"geometric mean of alc/hand over 1 instance\(s\): {NUMBER}x", result.stdout)
    import json
    row = json.loads(results.read_text(encoding="utf-8"))["rows"][0]
    assert row["length"] == 6 and len(row["alc_cpu_runs"]) == len(row["hand_cpu_runs"]) == 2
    assert row["ratio"] == row["alc_cpu"] / row["hand_cpu"] and row["alc_size"]["rules"] > 0
    table = subprocess.run([sys.executable, "bench/bench_suite.py", "--table", str(results)],
                           capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert table.returncode == 0 and re.search(r"^\| jugs_3_5 \| 2 \| 6 \(", table.stdout, re.M), table.stdout


def test_bench_suite_refuses_an_unknown_domain(tmp_path):
    result = subprocess.run([sys.executable, "bench/bench_suite.py", "--instance", "nosuch", "x.al"],
                            capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert result.returncode == 2 and "no suite domain nosuch" in result.stderr
