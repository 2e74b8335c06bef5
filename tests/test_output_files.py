"""`alc compile -o`: what it writes and where (alc/output.py).

Nothing is written through a symlink or outside the output folder, every file is
replaced whole or not at all, and the manifest goes last, so that no run leaves a
half-written program beside a manifest that vouches for it.
"""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alc.cli import app

from helpers import BLOCKS, RESTAURANT

RETURN_DISH = RESTAURANT.parent / "return_dish.al"


def run(*args):
    result = CliRunner().invoke(app, [str(a) for a in args])
    assert "Traceback" not in result.output
    if result.exception is not None:
        assert isinstance(result.exception, SystemExit), repr(result.exception)
    return result


def diagnostics(result) -> list[tuple[str, str, int, int]]:
    """(code, file, line, column) of each diagnostic a `--format json` run printed."""
    return [(d["code"], d["filename"], d["location"]["row"], d["location"]["column"])
            for d in json.loads(result.stdout)]


def snapshot(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def test_a_symlink_where_a_program_goes_is_refused_not_written_through(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    outside = tmp_path / "precious.txt"
    outside.write_text("keep me\n", encoding="utf-8")
    (out / "restaurant.lp").symlink_to(outside)
    result = run("compile", RESTAURANT, "-o", out, "--format", "json")
    assert result.exit_code == 1
    assert diagnostics(result) == [("O102", str(out / "restaurant.lp"), 1, 1)]
    assert outside.read_text(encoding="utf-8") == "keep me\n"
    assert (out / "restaurant.lp").is_symlink() and not (out / "restaurant.json").exists()


def test_a_symlink_where_the_manifest_goes_is_refused_before_anything_is_written(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    outside = tmp_path / "precious.json"
    outside.write_text("{}\n", encoding="utf-8")
    (out / "restaurant.json").symlink_to(outside)
    result = run("compile", RESTAURANT, RETURN_DISH, "-o", out, "--format", "json")
    assert result.exit_code == 1
    assert [d[0] for d in diagnostics(result)] == ["O102"]
    assert outside.read_text(encoding="utf-8") == "{}\n"
    assert sorted(p.name for p in out.iterdir()) == ["restaurant.json"]


def test_a_folder_where_a_program_goes_is_refused(tmp_path):
    out = tmp_path / "out"
    (out / "blocks.lp").mkdir(parents=True)
    result = run("compile", BLOCKS, "-o", out)
    assert result.exit_code == 1
    assert "O102" in result.stderr and "Traceback" not in result.stderr


def _limited(limit: int):
    def apply():
        import resource
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return apply


def test_a_file_size_limit_leaves_the_old_pair_whole(tmp_path):
    # The second compile's program is larger than the limit: before, the write was
    # cut at the limit and the truncated .lp was left beside the old .json.
    pytest.importorskip("resource")
    domain = tmp_path / "src" / "restaurant.al"
    domain.parent.mkdir()
    domain.write_text(RESTAURANT.read_text(encoding="utf-8"), encoding="utf-8")
    out = tmp_path / "out"
    assert run("compile", domain, "-o", out).exit_code == 0
    before = snapshot(out)
    extra = "".join(f"  move(R, L) causes has_location(R, L) if is_open(d2), has_location(R, a{n % 4 + 1}).\n"
                    for n in range(200))
    bigger = RESTAURANT.read_text(encoding="utf-8").replace("\nlaws\n", "\nlaws\n" + extra, 1)
    domain.write_text(bigger, encoding="utf-8")
    limit = len(before["restaurant.lp"]) + 1000
    done = subprocess.run([sys.executable, "-m", "alc", "compile", str(domain), "-o", str(out)],
                          preexec_fn=_limited(limit), capture_output=True, text=True, timeout=120)
    assert done.returncode == 1, done.stderr
    assert "O103" in done.stderr and "Traceback" not in done.stderr
    assert snapshot(out) == before   # the old pair, and no temporary file left behind


def test_the_manifest_is_replaced_last(tmp_path, monkeypatch):
    # A run that stops after the programs are in place (a crash, a kill) must leave
    # a manifest whose hashes do not match them, never a new manifest beside an old
    # or partial program.
    import alc.output

    out = tmp_path / "out"
    assert run("compile", RESTAURANT, RETURN_DISH, "-o", out).exit_code == 0
    old_manifest = (out / "restaurant.json").read_bytes()
    replaced: list[str] = []
    real_replace = os.replace

    def replace(source, destination):
        replaced.append(Path(destination).name)
        if Path(destination).suffix == ".json":
            raise OSError(28, "No space left on device")
        real_replace(source, destination)

    monkeypatch.setattr(alc.output.os, "replace", replace)
    edited = tmp_path / "restaurant.al"
    edited.write_text(RESTAURANT.read_text(encoding="utf-8") + "\n% edited\n", encoding="utf-8")
    result = run("compile", edited, RETURN_DISH, "-o", out, "--format", "json")
    assert replaced == ["restaurant.lp", "return_dish.lp", "restaurant.json"]
    assert result.exit_code == 1 and [d[0] for d in diagnostics(result)] == ["O103"]
    assert (out / "restaurant.json").read_bytes() == old_manifest
    recorded = json.loads(old_manifest)["program"]["sha256"]
    assert hashlib.sha256((out / "restaurant.lp").read_bytes()).hexdigest() != recorded
    assert not [p for p in out.iterdir() if p.name.endswith(".tmp")]


def test_files_are_synced_before_they_are_renamed(tmp_path, monkeypatch):
    import alc.output

    events: list[str] = []
    real_fsync, real_replace = os.fsync, os.replace
    monkeypatch.setattr(alc.output.os, "fsync", lambda fd: (events.append("fsync"), real_fsync(fd)))
    monkeypatch.setattr(alc.output.os, "replace",
                        lambda a, b: (events.append("replace"), real_replace(a, b)))
    assert run("compile", BLOCKS, "-o", tmp_path / "out").exit_code == 0
    # two files synced, two renames, then the folder synced
    assert events == ["fsync", "fsync", "replace", "replace", "fsync"]


@pytest.mark.parametrize("name", ["...al", "..al"])
def test_a_domain_whose_name_is_a_dot_name_is_refused(tmp_path, monkeypatch, name):
    # `...al` has the stem `..`: the default folder build/.. is the working folder.
    source = tmp_path / "src"
    source.mkdir()
    domain = source / name
    domain.write_text(BLOCKS.read_text(encoding="utf-8"), encoding="utf-8")
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    result = run("compile", domain, "--format", "json")
    assert result.exit_code == 1
    assert diagnostics(result) == [("O101", str(domain), 1, 1)]
    assert list(work.iterdir()) == []


def test_a_scenario_whose_name_is_a_dot_name_is_refused(tmp_path):
    scenario = tmp_path / "...al"
    scenario.write_text(RETURN_DISH.read_text(encoding="utf-8"), encoding="utf-8")
    out = tmp_path / "out"
    result = run("compile", RESTAURANT, scenario, "-o", out, "--format", "json")
    assert result.exit_code == 1
    assert diagnostics(result) == [("O101", str(scenario), 1, 1)]
    assert not out.exists()


def test_unsafe_names():
    from alc.output import unsafe_name

    assert all(unsafe_name(n) for n in ["", ".", "..", "a/b", "a\\b", "a\0b"])
    assert not any(unsafe_name(n) for n in ["restaurant", ".hidden", "a..b", "...", "a b"])


def test_written_files_have_the_usual_permissions(tmp_path):
    out = tmp_path / "out"
    assert run("compile", BLOCKS, "-o", out).exit_code == 0
    umask = os.umask(0)
    os.umask(umask)
    for name in ("blocks.lp", "blocks.json"):
        assert (out / name).stat().st_mode & 0o777 == 0o666 & ~umask
