"""Writing a compiled artifact: the ASP programs (.lp) and their manifest (.json).

Each file is written to a fresh temporary name in the output folder, synced, and
renamed over its destination (``os.replace``), so a reader sees either the old file
or the whole new one, never a part. The programs are renamed into place first and
the manifest, which records each program's sha256, last: a run cut short between
the renames leaves a manifest whose hashes do not match the programs beside it,
which ``alc.runtime.load`` refuses, rather than a half-written pair it accepts.

A symlink, folder or other non-regular file where a program or the manifest goes
is refused (O102), not written through and not replaced: writing through one is
how a compile wrote outside its folder, and replacing it would silently cut a link
that someone put there on purpose. The rename cannot follow a link made between
the check and the write either: it replaces the link itself. Output names come
from the domain's and scenario's file names; one that is empty, `.` or `..`, or
holds a path separator is refused (O101) before anything is written.
"""

from __future__ import annotations

import os
import secrets
import stat
from pathlib import Path

from alc import ast
from alc.diagnostics import Diagnostics

_SEPARATORS = ("/", "\\", "\0")


def unsafe_name(name: str) -> bool:
    """Whether an output name could leave its folder or name no file of its own."""
    return name in ("", ".", "..") or any(s in name for s in _SEPARATORS)


def check_names(names: list[tuple[str, str]], diagnostics: Diagnostics) -> bool:
    """Report each (name, the source file it comes from) that cannot name an output file."""
    fine = True
    for name, source in names:
        if unsafe_name(name):
            diagnostics.report("unsafe-output-name", ast.Span(source, 1, 1, 1, 1),
                               f"the output name `{name}`, from this file's name, is not a file name "
                               "of its own in the output folder",
                               help="rename the file, e.g. `domain.al`: its name without `.al` names "
                                    "the .lp and .json files")
            fine = False
    return fine


def write_files(folder: Path, files: list[tuple[str, str]], diagnostics: Diagnostics) -> list[Path] | None:
    """Write (file name, text) pairs into ``folder`` in order, each atomically; the
    last should be the manifest. The paths written, or None with diagnostics."""
    targets = [(folder / name, text) for name, text in files]
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        _unwritable(diagnostics, folder, error)
        return None
    for path, _ in targets:
        if not _fits(path, diagnostics):
            return None
    staged: list[tuple[str, Path]] = []
    renamed = 0
    try:
        # Every file is written in full before any is renamed: a full disk or a file
        # size limit (RLIMIT_FSIZE) then leaves the old artifact as it was.
        for path, text in targets:
            staged.append((_stage(folder, path.name, text), path))
        for temporary, path in staged:
            os.replace(temporary, path)
            renamed += 1
    except OSError as error:
        _unwritable(diagnostics, folder, error, untouched=renamed == 0)
        return None
    finally:
        for temporary, _ in staged[renamed:]:
            try:
                os.unlink(temporary)
            except OSError:
                pass
    _sync_folder(folder)
    return [path for path, _ in targets]


def _fits(path: Path, diagnostics: Diagnostics) -> bool:
    """Whether ``path`` is free or a regular file (checked without following a link)."""
    try:
        mode = os.lstat(path).st_mode
    except FileNotFoundError:
        return True
    except OSError as error:
        _unwritable(diagnostics, path, error)
        return False
    if stat.S_ISREG(mode):
        return True
    what = "a symbolic link" if stat.S_ISLNK(mode) else "a folder" if stat.S_ISDIR(mode) \
        else "not a regular file"
    diagnostics.report("output-not-a-file", ast.Span(str(path), 1, 1, 1, 1),
                       f"{path} is {what}: alc writes its output only as regular files of its own",
                       help="remove it, or give another output folder with `-o`")
    return False


def _stage(folder: Path, name: str, text: str) -> str:
    """A new file in ``folder`` holding ``text``, synced to disk; its path."""
    # O_EXCL creates the file or fails: it never opens an existing file or a link.
    # Unlike mkstemp's 0600, mode 0666 less the umask gives what a plain write gave.
    while True:
        temporary = str(folder / f".{name}.{secrets.token_hex(6)}.tmp")
        try:
            descriptor = os.open(temporary, os.O_WRONLY | os.O_CREAT | os.O_EXCL
                                 | getattr(os, "O_BINARY", 0), 0o666)
            break
        except FileExistsError:
            continue
    try:
        with os.fdopen(descriptor, "wb") as stream:
            stream.write(text.encode("utf-8"))
            stream.flush()
            os.fsync(stream.fileno())
    except BaseException:
        os.unlink(temporary)
        raise
    return temporary


def _sync_folder(folder: Path) -> None:
    """Make the renames durable: sync the folder's entry list, where the platform can."""
    try:
        descriptor = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    except OSError:   # Windows opens no folder this way; its renames are metadata-journaled
        return
    try:
        os.fsync(descriptor)
    except OSError:   # some file systems cannot sync a folder; the files themselves are synced
        pass
    finally:
        os.close(descriptor)


def _unwritable(diagnostics: Diagnostics, path: Path, error: OSError, untouched: bool = True) -> None:
    help = ("the files already there are left as they were" if untouched else
            "the manifest was not replaced: it does not match the programs now beside it, "
            "so the runtime refuses the pair; compile again")
    diagnostics.report("unwritable-output", ast.Span(str(path), 1, 1, 1, 1),
                       f"cannot write to {path}: {error.strerror or error}", help=help)
