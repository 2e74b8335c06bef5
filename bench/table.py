"""Every benchmark of bench/, run with ``--json``, and the table of
docs/performance.md made from their reports (bench/harness.py).

    bench/run                      # every benchmark, full size: about an hour
    bench/run --quick              # each one small and once: a smoke test (its figures are not the targets')
    bench/run --only compile lint  # some of them
    bench/run --save DIR           # also keep each report as DIR/NAME.json
    bench/run --from DIR/*.json    # the table from kept reports, running nothing

A benchmark that fails is a row saying so, and the exit code is 1.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BENCHMARKS = ("compile", "plan", "lint", "lsp", "run", "belief", "world", "diagnosis", "startup")


def run(name: str, quick: bool) -> dict:
    """One benchmark's report, or a report of its failure."""
    command = [sys.executable, "-m", f"bench.bench_{name}", "--json"] + (["--quick"] if quick else [])
    result = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    if result.returncode == 0:
        try:
            return json.loads(result.stdout)
        except ValueError:
            pass
    tail = (result.stderr.strip().splitlines() or ["no output"])[-1]
    return {"benchmark": f"bench_{name}", "command": " ".join(command[1:]), "failed": tail,
            "figures": [], "provenance": {}}


def _value(figure: dict) -> str:
    value, unit = figure["value"], figure["unit"]
    if unit == "s" and value < 1:
        return f"{value * 1000:.1f} ms"
    return f"{value:.3g} {unit}".rstrip()


def table(reports: list[dict]) -> str:
    """The markdown table: one row per figure, grouped by target."""
    lines = ["| target | figure | value | met | command | commit |", "| --- | --- | --- | --- | --- | --- |"]
    for report in reports:
        where = report.get("provenance", {})
        commit = (where.get("commit") or "?") + ("+" if where.get("local_changes") else "")
        command = f"`{report['command']}`"
        if "failed" in report:
            lines.append(f"| {report['benchmark']} | failed: {report['failed']} | | | {command} | {commit} |")
            continue
        for figure in report["figures"]:
            met = {True: "met", False: "**not met**", None: "-"}[figure["met"]]
            if report.get("quick") and figure["met"] is not None:
                met += " (quick)"
            lines.append(f"| {figure['target']} | {figure['name']} | {_value(figure)} | {met} | {command} "
                         f"| {commit} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="each benchmark small and once (a smoke test)")
    parser.add_argument("--only", nargs="+", choices=BENCHMARKS, help="run only these")
    parser.add_argument("--save", type=Path, help="keep each report as DIR/bench_NAME.json")
    parser.add_argument("--from", dest="kept", nargs="+", type=Path, help="make the table from these reports")
    args = parser.parse_args(argv)
    if args.kept:
        reports = [json.loads(path.read_text(encoding="utf-8")) for path in args.kept]
    else:
        reports = []
        for name in args.only or BENCHMARKS:
            print(f"bench/run: bench_{name}{' --quick' if args.quick else ''}", file=sys.stderr, flush=True)
            reports.append(run(name, args.quick))
            if args.save:
                args.save.mkdir(parents=True, exist_ok=True)
                (args.save / f"bench_{name}.json").write_text(json.dumps(reports[-1], indent=2) + "\n",
                                                              encoding="utf-8")
    loads = sorted({tuple(r["provenance"].get("load", [])[:1]) for r in reports if r.get("provenance")})
    print(table(reports))
    if loads:
        print(f"\nload average (1 min) at the start of each benchmark: "
              f"{', '.join(str(l[0]) for l in loads if l)}")
    return 1 if any("failed" in r for r in reports) else 0


if __name__ == "__main__":
    sys.exit(main())
