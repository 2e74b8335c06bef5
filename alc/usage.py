"""`alc --help` without importing typer.

Importing typer alone costs 1.6 times what `python -c "import clingo"` does
(bench/bench_startup.py), so the top-level help, the one invocation that does
nothing but print, is answered here with the text typer itself prints for it
(click's plain form, at a terminal of 80 columns or more, where that form is 78
columns wide whatever the terminal). Anything else, a narrower terminal or a
program name that would wrap the usage line included, goes to typer.

tests/test_cli.py checks that TEXT is what typer prints for the app in alc/cli.py;
after changing a command's docstring, or adding a command, print the new text
with `python -m alc.usage` and paste it below.
"""

from __future__ import annotations

import os
import sys

TEXT = """\
Usage: {prog} [OPTIONS] COMMAND [ARGS]...

  Compile AL system descriptions to clingo ASP, plan, and explain.

Options:
  --help  Show this message and exit.

Commands:
  compile     Compile DOMAIN (and SCENARIO) to DIR/<name>.lp and the...
  plan        Find a shortest plan from the scenario's current step to...
  explain     Explain the unexpected: exogenous actions and CR rule...
  query       Whether LITERAL holds in every answer set (true), in none...
  schema      Print the belief schema of every action of DOMAIN (or of...
  lint        Lint domains and scenarios: the compiler's checks and the W...
  run         Execute the scenario's task in a world: plan, act, look,...
  experiment  Run paired trials of mixed, asp and prob on tasks drawn...
  lsp         Run the language server for .al files over stdin and stdout...
"""

# click wraps the usage line of a longer program name, and narrows its help below
# 80 columns: those go to typer.
LONGEST_PROGRAM_NAME = 24
COLUMNS = 80


def answers(arguments: list[str]) -> bool:
    """Whether these command-line arguments ask for the top-level help and this
    module prints exactly what typer would."""
    if arguments != ["--help"] or len(program_name()) > LONGEST_PROGRAM_NAME:
        return False
    import shutil

    return shutil.get_terminal_size().columns >= COLUMNS


def program_name() -> str:
    """The program's name as click's help shows it: the script's file name, or
    `python -m PACKAGE` when Python ran a package's __main__."""
    main = sys.modules["__main__"]
    path = sys.argv[0]
    package = getattr(main, "__package__", None)
    if package in (None, ""):
        return os.path.basename(path)
    name = os.path.splitext(os.path.basename(path))[0]
    if name != "__main__":
        package = f"{package}.{name}"
    return f"python -m {package.lstrip('.')}"


def show() -> None:
    """Print the help and end the process with exit code 0, as typer does."""
    if sys.stdout is not None:
        try:
            sys.stdout.write(TEXT.replace("{prog}", program_name(), 1))
            sys.stdout.flush()
        except (OSError, ValueError):   # a reader that went away, a closed stream
            pass
    os._exit(0)


def rendered(program: str = "alc-program") -> str:
    """What typer prints for `alc --help` at 80 columns, with ``{prog}`` in
    place of the program's name (to paste into TEXT, or to compare with it)."""
    import subprocess

    script = ("import sys\n"
              f"sys.argv = [{program!r}, '--help']\n"
              "from alc.cli import main\n"
              "main()\n")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          env=dict(os.environ, COLUMNS=str(COLUMNS)), check=True)
    return done.stdout.replace(program, "{prog}", 1)


if __name__ == "__main__":
    print(rendered(), end="")
