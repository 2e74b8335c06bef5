"""The `alc` command.

Exit codes as ruff's: 0 clean, 1 diagnostics reported (or no plan), 2 usage or
internal error; and 3 when `--time-limit` is reached, 130 on Ctrl-C (alc/stop.py).
Bad input never shows a traceback.
"""

from __future__ import annotations

import gc
import json
import os
import sys
import time
from contextlib import contextmanager
from enum import Enum
from pathlib import Path
from typing import TYPE_CHECKING, Optional

import typer

from alc.experiment.command import experiment_command
from alc.limits import MAX_STEPS
from alc.run_command import run_command

# Each command imports the compiler, the solver, lint, the language server or the
# runtime when it runs, not when the command line is read: `alc --help`, or a
# command line typer refuses, then costs the interpreter, typer and this file
# (tests/test_startup.py checks which modules `import alc.cli` brings in).
if TYPE_CHECKING:
    from alc.pipeline import Compiled

# Help and usage errors in click's plain form: typer's rich panels import rich and
# markdown-it, which made `alc --help` cost 2.5 times what the plain form does.
app = typer.Typer(add_completion=False, no_args_is_help=True, pretty_exceptions_enable=False,
                  rich_markup_mode=None, help="Compile AL system descriptions to clingo ASP, plan, and explain.")


class Format(str, Enum):
    text = "text"
    json = "json"


ExistingFile = typer.Argument(..., exists=True, dir_okay=False, readable=True)
TimeLimitOption = typer.Option(None, "--time-limit", min=0.0, metavar="SECONDS",
                               help="stop after this many seconds (exit code 3)")


def _deadline(seconds: Optional[float]) -> Optional[float]:
    """The ``time.monotonic()`` at which a command given ``--time-limit SECONDS``
    stops, from now; the watcher (alc/stop.py) ends the process shortly after it
    if a ground call, which clingo cannot interrupt, runs past it."""
    if seconds is None:
        return None
    from alc import stop

    deadline = time.monotonic() + seconds
    stop.arm(deadline)
    return deadline


def _fail(diagnostics, sources: dict[str, str], format: Format, code: int = 1) -> None:
    from alc.diagnostics import Diagnostics, dumps, render_all

    items = diagnostics.sorted() if isinstance(diagnostics, Diagnostics) else list(diagnostics)
    if format is Format.json:
        typer.echo(dumps(items))
    else:
        typer.echo(render_all(items, sources), err=True)
        errors = sum(1 for d in items if d.severity == "error")
        typer.echo(f"alc: {errors} error(s)", err=True)
    raise typer.Exit(code)


@contextmanager
def _clingo_errors(compiled: Compiled, format: Format):
    """clingo refusing a compiled program is reported as P103, not a traceback;
    the time limit ends the command with exit code 3; alc refusing to give clingo
    a program that holds what alc never writes (alc.guard) is P104, with exit code
    2: no AL file can make the compiler write that, so it is alc's fault (a bug,
    or an altered install), not the input's."""
    from alc.diagnostics import Diagnostics
    from alc.guard import Refused
    from alc.solve import SolveError, TimeLimit

    try:
        yield
    except TimeLimit:
        _time_up()
    except Refused as refused:
        diagnostics = Diagnostics()
        diagnostics.report("refused-program", None, f"the program handed to clingo holds {refused}",
                           help="alc never writes this: please report it with the files")
        _fail(diagnostics, compiled.sources, format, code=2)
    except SolveError as error:
        diagnostics = Diagnostics()
        for message in error.messages or [str(error)]:
            diagnostics.report("clingo-message", None, message,
                               help="this is a bug in alc's translation: please report it with the files")
        _fail(diagnostics, compiled.sources, format)


def _time_up() -> None:
    from alc.stop import TIME_LIMIT, TIME_LIMIT_MESSAGE

    typer.echo(TIME_LIMIT_MESSAGE, err=True)
    raise typer.Exit(TIME_LIMIT)


def compile_files(domain: Path, scenario: Optional[Path] = None,
                  calibration: Optional[Path] = None) -> Compiled:
    """``alc.pipeline.compile_files``, imported by the first command that compiles."""
    from alc.pipeline import compile_files

    return compile_files(domain, scenario, calibration)


def _compile(domain: Path, scenario: Optional[Path], format: Format,
             calibration: Optional[Path] = None) -> Compiled:
    """The compiled files. In a process that runs one command (``main``), the cycle
    collector leaves their objects alone from now on (``gc.freeze``): they live
    until the command ends. compile_files keeps the collector off while it runs,
    so its first collection after would walk every object the compile made (0.08
    to 0.16 s after 10,000 laws), to free none."""
    from alc.diagnostics import CompileFailed
    from alc.parse import collector_paused

    try:
        with collector_paused():
            compiled = compile_files(domain, scenario, calibration)
            if _ONE_SHOT:
                gc.freeze()
        return compiled
    except CompileFailed as failure:
        _fail(failure.diagnostics, failure.sources, format)


@app.command("compile")
def compile_command(
    domain: Path = ExistingFile,
    scenario: Optional[Path] = typer.Argument(None, exists=True, dir_okay=False, readable=True,
                                              help="a scenario whose facts to compile too"),
    output: Optional[Path] = typer.Option(None, "-o", "--output", file_okay=False,
                                          help="the output folder (default: build/<domain>)"),
    calibration: Optional[Path] = typer.Option(None, "--calibration", exists=True, dir_okay=False,
                                               help="the belief calibration (default: DOMAIN.calibration.json "
                                                    "beside the domain, if there is one)"),
    format: Format = typer.Option(Format.text, "--format"),
) -> None:
    """Compile DOMAIN (and SCENARIO) to DIR/<name>.lp and the manifest DIR/<name>.json."""
    compiled = _compile(domain, scenario, format, calibration)
    written = _write(compiled, output, format)
    if format is Format.json:
        typer.echo(json.dumps({"written": [str(p) for p in written]}, indent=2))
    else:
        for path in written:
            typer.echo(f"wrote {path}")


def _write(compiled: Compiled, folder: Path | None, format: Format) -> list[Path]:
    """Write the programs, then the manifest, each atomically (alc/output.py)."""
    from alc.diagnostics import Diagnostics
    from alc.output import check_names, write_files

    if compiled.scenario is not None and compiled.scenario_name == compiled.name:
        typer.echo(f"alc: the scenario's program would overwrite the domain's {compiled.name}.lp: "
                   "give the scenario a file name of its own", err=True)
        raise typer.Exit(2)
    diagnostics = Diagnostics()
    names = [(compiled.name, compiled.model.domain.path)]
    if compiled.scenario is not None:
        names.append((compiled.scenario_name, compiled.model.documents[-1].path))
    if not check_names(names, diagnostics):
        _fail(diagnostics, compiled.sources, format)
    folder = folder or Path("build") / compiled.name
    files = [(f"{compiled.name}.lp", compiled.domain.text)]
    if compiled.scenario is not None:
        files.append((f"{compiled.scenario_name}.lp", compiled.scenario.text))
    files.append((f"{compiled.name}.json", compiled.manifest_text()))
    written = write_files(folder, files, diagnostics)
    if written is None:
        _fail(diagnostics, compiled.sources, format)
    return written


# The longest plan `alc plan` looks for unless told: five times the 20 it was,
# which a 33-step problem ran into. It bounds only the search for a goal that no
# plan reaches (a domain of one range sort searched all 1,000 steps a history may
# run to in 17 to 23 s, and 100 in 1.1 to 1.4 s); --time-limit bounds any search.
PLAN_STEPS = 100


class Semantics(str, Enum):
    cardinality = "cardinality"
    subset = "subset"


SemanticsOption = typer.Option(Semantics.cardinality, "--cr-semantics",
                               help="CR rules: fewest applications (cardinality) or subset-minimal")


@app.command("plan")
def plan_command(
    domain: Path = ExistingFile,
    scenario: Path = ExistingFile,
    max_steps: int = typer.Option(PLAN_STEPS, "--max-steps", min=0, max=MAX_STEPS,
                                  help=f"the longest plan to look for (at most {MAX_STEPS}); "
                                       "--time-limit bounds the search by time"),
    all_plans: bool = typer.Option(False, "--all", help="list every distinct shortest plan"),
    concurrent: bool = typer.Option(False, "--concurrent",
                                    help="let several agent actions happen at one step"),
    semantics: Semantics = SemanticsOption,
    format: Format = typer.Option(Format.text, "--format"),
    time_limit: Optional[float] = TimeLimitOption,
) -> None:
    """Find a shortest plan from the scenario's current step to its goal, after
    explaining the history if it needs it."""
    from alc.diagnostics import Diagnostics
    from alc.explain import plan_scenario

    deadline = _deadline(time_limit)
    compiled = _compile(domain, scenario, format)
    if not compiled.model.goals:
        diagnostics = Diagnostics()
        diagnostics.report("no-goal", None, f"{scenario} has no `goal` section: there is nothing to plan for")
        _fail(diagnostics, compiled.sources, format)
    with _clingo_errors(compiled, format):
        result = plan_scenario(compiled, max_steps, all_plans, not concurrent, semantics.value, deadline)
    if result.status == "inconsistent":
        _unexplainable(compiled, scenario, format, deadline)
    if format is Format.json:
        typer.echo(json.dumps(result.to_json(), indent=2))
    elif result.status == "found":
        if result.assumed:
            typer.echo("the history is explained by " + ", ".join(_expl_text(a) for a in result.assumed))
        _print_plans(result)
    if result.status != "found":
        if format is Format.text:
            typer.echo(f"no plan of at most {max_steps} steps", err=True)
        raise typer.Exit(1)


def _expl_text(atom: str) -> str:
    """`expl(lock(d2),1)` as `lock(d2) at step 1`."""
    inner = atom[len("expl("):-1]
    action, _, step = inner.rpartition(",")
    return f"{action} at step {step}"


def _unexplainable(compiled: Compiled, scenario: Path, format: Format,
                   deadline: Optional[float] = None, spans=None) -> None:
    """P102 at each record no explanation reconciles (``spans``, found here unless
    given)."""
    from alc.diagnostics import Diagnostics
    from alc.explain import conflicts

    diagnostics = Diagnostics()
    if spans is None:
        with _clingo_errors(compiled, format):
            spans = conflicts(compiled, deadline)
    start = compiled.lowered_scenario.current_step
    if not spans:
        diagnostics.report("inconsistent-history", None,
                           f"no explanation makes the history of {scenario.name} up to step {start} consistent")
    for span in spans:
        diagnostics.report("inconsistent-history", span,
                           "no explanation reconciles this record with the rest of the history",
                           help="the domain's exogenous actions cannot account for it: check the record, "
                                "or declare the exogenous action that would explain it")
    _fail(diagnostics, compiled.sources, format)


@app.command("explain")
def explain_command(
    domain: Path = ExistingFile,
    scenario: Path = ExistingFile,
    every: bool = typer.Option(False, "--all", help="every explanation, not only the minimal ones"),
    semantics: Semantics = SemanticsOption,
    format: Format = typer.Option(Format.text, "--format"),
    time_limit: Optional[float] = TimeLimitOption,
) -> None:
    """Explain the unexpected: exogenous actions and CR rule applications that make
    the scenario's history consistent."""
    from alc.explain import explain

    deadline = _deadline(time_limit)
    compiled = _compile(domain, scenario, format)
    with _clingo_errors(compiled, format):
        result = explain(compiled, every, semantics.value, deadline)
    if result.status == "unexplainable" and format is Format.json:
        # One document, as for any other outcome: the records in conflict are its
        # `conflicts` (each where it stands in the scenario), and the exit code says
        # that nothing explains the history.
        typer.echo(json.dumps(result.to_json(), indent=2))
        raise typer.Exit(1)
    if result.status == "unexplainable":
        _unexplainable(compiled, scenario, format, deadline, result.conflicts)
    if format is Format.json:
        typer.echo(json.dumps(result.to_json(), indent=2))
        return
    for line in explanation_lines(result):
        typer.echo(line)


def explanation_lines(result) -> list[str]:
    """The text of `alc explain`: every explanation its JSON lists. The defaults
    that do not hold in all of them are noted once, after them; those that do not
    hold in some only are part of each explanation where they do not."""
    explanations = result.explanations
    common = set.intersection(*(set(e.defaults) for e in explanations)) if explanations else set()
    step, count = result.current_step, len(explanations)
    if result.status == "consistent" and count <= 1:
        return [f"the history up to step {step} is consistent: nothing to explain"] + _defaults_note(common)
    if result.status == "consistent":
        # Nothing unexpected happened, but the answer sets differ in which defaults
        # give way: each is an alternative.
        lines = [f"the history up to step {step} is consistent, with {count} alternative sets of defaults"
                 " that do not hold:"]
    else:
        kind = "explanation" if result.mode == "all" else "minimal explanation"
        lines = [f"{count} {kind}{'s' if count != 1 else ''} of the history up to step {step}:"]
    for number, explanation in enumerate(explanations, start=1):
        parts = [f"{action} happened at step {at}" for action, at in explanation.exogenous]
        parts += [f"{literal} (by {rule})" for rule, literal in explanation.assumptions]
        parts += [f"{name} does not hold ({literal})" for name, literal in explanation.defaults
                  if (name, literal) not in common]
        if not parts:
            parts = ["only the defaults noted below do not hold" if explanation.defaults
                     else "nothing unexpected"]
        lines.append(f"  {number}. " + "; ".join(parts))
    return lines + _defaults_note(common)


def _defaults_note(common) -> list[str]:
    """The defaults that do not hold in every explanation, as a note."""
    if not common:
        return []
    return ["defaults that do not hold: " + "; ".join(f"{name} ({literal})" for name, literal in sorted(common))]


@app.command("query")
def query_command(
    domain: Path = ExistingFile,
    scenario: Path = ExistingFile,
    literal: str = typer.Argument(..., help="a ground literal, e.g. 'is_open(d2)'; "
                                  "put `--` before a negated one: -- '-in_hand(rob1, ds1)'"),
    at: Optional[int] = typer.Option(None, "--at", min=0, max=MAX_STEPS,
                                     help="the step of a fluent (default: the current step; a later one: "
                                          "what holds if nothing more happens)"),
    semantics: Semantics = SemanticsOption,
    format: Format = typer.Option(Format.text, "--format"),
    time_limit: Optional[float] = TimeLimitOption,
) -> None:
    """Whether LITERAL holds in every answer set (true), in none (false), or in
    some (unknown), after explaining the history if it needs it."""
    from alc.check import check_query
    from alc.diagnostics import Diagnostics
    from alc.explain import query
    from alc.parse import parse_literal

    deadline = _deadline(time_limit)
    compiled = _compile(domain, scenario, format)
    diagnostics = Diagnostics()
    sources = dict(compiled.sources, **{"<query>": literal})
    parsed = parse_literal(literal, "<query>", diagnostics)
    if parsed is None or not check_query(compiled.model, parsed, diagnostics):
        _fail(diagnostics, sources, format)
    if at is not None and parsed.atom.name not in {p.name for p in compiled.model.signature.fluents()}:
        diagnostics.report("step-of-static", parsed.span,
                           f"`{parsed.atom.name}` is a static: it has one value at every step, and no step to ask at",
                           help="leave out --at")
        _fail(diagnostics, sources, format)
    with _clingo_errors(compiled, format):
        result = query(compiled, parsed, at, semantics.value, deadline)
    if result is None:
        _unexplainable(compiled, scenario, format, deadline)
    if format is Format.json:
        typer.echo(json.dumps(result.to_json(), indent=2))
        return
    for line in query_lines(result):
        typer.echo(line)


def query_lines(result) -> list[str]:
    """The text of `alc query`: the answer, and for `unknown` how the answer sets
    divide."""
    where = "" if result.step is None else f" at step {result.step}"
    if result.after:
        where += f" ({result.after} step{'s' if result.after != 1 else ''} after the history, if nothing more happens)"
    lines = [f"{result.literal}{where}: {result.answer}"]
    if result.answer != "unknown":
        return lines
    neither = result.answer_sets - result.holds_in - result.complement_in
    if result.holds_in == 0 and result.complement_in == 0:
        lines.append("  neither it nor its complement follows: nothing concludes it either way")
    elif neither:
        lines.append(f"  of the {result.answer_sets} distinct values across answer sets, it holds in "
                     f"{result.holds_in}, its complement in {result.complement_in}, and neither in {neither}")
    else:
        lines.append(f"  of the {result.answer_sets} distinct values across answer sets, it holds in "
                     f"{result.holds_in} and its complement in {result.complement_in}")
    return lines


def _print_plans(result) -> None:
    count = len(result.plans)
    steps = "step" if result.length == 1 else "steps"
    timing = result.timing
    header = (f"{'plans' if count > 1 else 'plan'} of {result.length} {steps} from step {result.start}"
              f" (ground {timing.ground_seconds:.3f}s, solve {timing.solve_seconds:.3f}s)")
    typer.echo(header + (f": {count} distinct" if count > 1 else ""))
    for number, plan in enumerate(result.plans, start=1):
        if count > 1:
            typer.echo(f"plan {number}:")
        for step in plan:
            typer.echo(f"  {step.step:>3}  {', '.join(step.actions)}")


@app.command("schema")
def schema_command(
    domain: Path = ExistingFile,
    action: Optional[str] = typer.Option(None, "--action", help="only this action's schema"),
    calibration: Optional[Path] = typer.Option(
        None, "--calibration", exists=True, dir_okay=False, readable=True,
        help="a calibration file (JSON or TOML; default: <domain>.calibration.json or .toml beside DOMAIN)"),
    format: Format = typer.Option(Format.text, "--format"),
) -> None:
    """Print the belief schema of every action of DOMAIN (or of one): its random
    variables, expected outcome and observation model."""
    from alc.schema import DEFAULT, manifest_fields, render_text

    compiled = _compile(domain, None, format, calibration)
    fields = manifest_fields(compiled.model, compiled.calibration)
    schemas = fields["schemas"]
    if action is not None:
        if action not in schemas:
            from alc.diagnostics import Diagnostics, suggest

            diagnostics = Diagnostics()
            diagnostics.report("unknown-schema-action", None, f"`{action}` is not an action of {domain.name}",
                               help=suggest(action, schemas) or f"the actions are {', '.join(schemas)}")
            _fail(diagnostics, compiled.sources, format)
        schemas = {action: schemas[action]}
    if format is Format.json:
        from alc.emit import MANIFEST_VERSION

        typer.echo(json.dumps({"version": MANIFEST_VERSION, "calibration": fields["calibration"],
                               "schemas": schemas}, indent=2, sort_keys=True))
    else:
        typer.echo(render_text(schemas, compiled.calibration or DEFAULT), nl=False)


@app.command("lint")
def lint_command(
    paths: list[Path] = typer.Argument(..., exists=True, readable=True,
                                       help="files, or folders to lint every .al file below"),
    format: str = typer.Option("text", "--format", help="text, json or github"),
    select: Optional[str] = typer.Option(None, "--select", help="code prefixes to apply, e.g. W2,W301"),
    ignore: Optional[str] = typer.Option(None, "--ignore", help="code prefixes to leave out, e.g. W201"),
    max_steps: Optional[int] = typer.Option(None, "--max-steps", min=0, max=MAX_STEPS,
                                            help="the longest plan W501 looks for (default 12)"),
    domain: Optional[Path] = typer.Option(None, "--domain", exists=True, dir_okay=False,
                                          help="the domain of the scenarios (default: the one beside each)"),
    config: Optional[Path] = typer.Option(None, "--config", exists=True, dir_okay=False,
                                          help="a pyproject.toml to read [tool.alc.lint] from"),
    time_limit: Optional[float] = TimeLimitOption,
) -> None:
    """Lint domains and scenarios: the compiler's checks and the W rules of docs/lint.md."""
    from alc.lint.formats import run

    deadline = _deadline(time_limit)
    raise typer.Exit(run(paths, format, select, ignore, max_steps, domain, config,
                         echo=typer.echo, echo_err=lambda text: typer.echo(text, err=True), deadline=deadline))


app.command("run")(run_command)
app.command("experiment")(experiment_command)


@app.command("lsp")
def lsp_command() -> None:
    """Run the language server for .al files over stdin and stdout (for editors;
    see docs/editors.md)."""
    from alc.lsp import serve

    serve()


def _tune_collector() -> None:
    """Fewer cycle collections: a command builds a large structure that lives to
    its end (the AST, the model, the programs) and frees little of it in cycles,
    so a young collection every 700 allocations, Python's default, mostly walks
    objects that stay. One every 100,000 made lint of 10,000 laws about 7% faster
    in process; the old generations keep their default rhythm."""
    gc.set_threshold(100_000, 50, 10)


# Whether this process runs one command and ends (``main``; not a test's
# CliRunner, whose process goes on).
_ONE_SHOT = False


def main() -> None:
    """Entry point: run the app; an unexpected exception is an internal error (exit 2)."""
    global _ONE_SHOT
    _ONE_SHOT = True
    _tune_collector()
    try:
        from alc import fastcli   # a plain command line without typer's coercion (see there)

        if not fastcli.run(app, sys.argv[1:]):
            app(standalone_mode=True)
    except SystemExit as done:
        _leave(done.code)
    except KeyboardInterrupt:
        _leave(130)
    except MemoryError:   # clingo's bad_alloc too: a problem too large, not a bug to report
        typer.echo("alc: out of memory: the problem is too large for this machine (a history of"
                   " many steps, a large range, many objects)", err=True)
        _leave(1)
    except Exception as error:  # an alc bug, not bad input: say so without a traceback
        typer.echo(f"alc: internal error: {type(error).__name__}: {error}", err=True)
        typer.echo("alc: please report this with the files that caused it", err=True)
        _leave(2)
    _leave(0)


def _leave(code) -> None:
    """Exit with ``code`` (as SystemExit reads it) once the output is flushed,
    without the interpreter's teardown: freeing, one by one, the objects of a
    large run (the AST, the model, clingo's controls) took 0.4 to 0.8 s after
    `alc lint` of 10,000 laws had printed everything. Every file alc writes is
    closed by then, and alc registers no exit handlers."""
    if code is None:
        code = 0
    elif not isinstance(code, int):
        if sys.stderr is not None:
            print(code, file=sys.stderr)
        code = 1
    for stream in (sys.stdout, sys.stderr):
        if stream is None:   # its descriptor was closed when alc started (`alc ... >&-`)
            continue
        try:
            stream.flush()
        except (OSError, ValueError):   # a reader that went away (`alc plan ... | head`), or
            pass                        # a stream closed already (the language server's)
    os._exit(code)
