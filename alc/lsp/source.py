"""One .al file as the language server holds it: cut into chunks of statements,
each parsed once and kept while its text is unchanged, and checked incrementally.

A file is cut after every line that ends a statement (a period at the end of the
line, comments aside), so every chunk starts at column 1. A chunk is parsed with
the keyword of the section it is in put on a line before it, and its AST is kept
in the coordinates it was parsed at: its *origin* is the line its first line had
then. Where the chunk now starts is its current line; the difference is its
*delta*. An edit that adds a line above a chunk changes only the chunk's delta,
so nothing below the edit is parsed again.

Checking is split the same way. Declarations, defaults, CR rules and preferences
(the *core*: few, and what other statements depend on) are checked on every
change, in the file's real coordinates. Every other law is checked once, and its
diagnostics kept, until its text changes or the part of the signature it reads
does (the sorts and objects, and the statics, fluents and actions it names).

``Source.check`` gives what a whole-file ``parse`` then ``check`` gives. Where a
chunk has a syntax error, the file is parsed and checked whole, as the compiler
does: the parser's recovery from an error blanks text up to the next period or
section keyword, wherever it stands, and reports at most 50 errors a file, so
chunk by chunk it would report other errors, and other statements would survive
to be checked (a random edit of the shipped domains left 127 of 1,200 states
reported differently). A file of more than ``WHOLE_PARSE`` characters is still
checked chunk by chunk then, to keep each check within a second or so; its
syntax errors can differ from the compiler's until they are mended.
"""

from __future__ import annotations

import bisect
import gc
import re
from dataclasses import dataclass

from alc import ast
from alc.check import Model, check, check_laws
from alc.diagnostics import Diagnostic, Diagnostics
from alc.parse import SECTION_KEYWORDS, parse
from alc.signature import Signature

# The comments of grammar/al.lark, masked as alc/parse.py masks them.
_COMMENT = re.compile(r"%\*(?:.|\n)*?\*%|%[^\n]*")
_NOT_NEWLINE = re.compile(r"[^\n]")
_NEXT_CHAR = re.compile(r"\s*(\S?)")
DECLARING = frozenset({"sorts", "statics", "fluents", "actions"})
CORE = (ast.SortDecl, ast.RangeSort, ast.ObjectDecl, ast.SignatureDecl,
        ast.CrRule, ast.Default, ast.Preference, ast.DefaultException)
GROUP = 200  # chunks parsed in one call of the parser, while they parse cleanly
FREEZE = 2000  # chunks parsed at once past which their objects leave the collector's care
WHOLE_PARSE = 200_000  # characters up to which a file with a syntax error is checked whole


def mask(text: str) -> str:
    """The text with every comment blanked, newlines kept."""
    return _COMMENT.sub(lambda m: _NOT_NEWLINE.sub(" ", m.group()), text)


def headers(masked: str) -> list[tuple[int, str]]:
    """The offsets and words of the section keywords that open a section, as the
    parser and its recovery take them: a keyword where a name belongs
    (`d: initially f.`, `goal : robot.`, `f(goal)`) opens none, while one after a
    broken statement (`f :- g` then `objects`) does."""
    found = []
    for word in SECTION_KEYWORDS:  # str.find is many times faster than a regex here
        at = masked.find(word)
        while at >= 0:
            end = at + len(word)
            if not (_is_name_char(masked, at - 1) or _is_name_char(masked, end)):
                before = masked[max(0, at - 200):at].rstrip()[-2:]
                after = _NEXT_CHAR.match(masked, end).group(1)
                if before in (":-", "<-") or (before[-1:] not in (":", ",", "(", "-")
                                              and after not in (":", ",", "(", ")", "=")):
                    found.append((at, word))
            at = masked.find(word, end)
    return sorted(found)


def _is_name_char(text: str, index: int) -> bool:
    return 0 <= index < len(text) and (text[index].isalnum() or text[index] == "_")


def declares_signature(text: str) -> bool:
    """Whether a file declares sorts, statics, fluents or actions: a domain."""
    return any(word in DECLARING for _, word in headers(mask(text)))


def shift(node, delta: int):
    """The node (a span, an AST node, a diagnostic, or a tuple of them) moved down
    by ``delta`` lines."""
    return node if delta == 0 else ast.transform(node, lambda n: _moved(n, delta) if type(n) is ast.Span else n)


def _moved(span: ast.Span, delta: int) -> ast.Span:
    return ast.Span(span.path, span.line + delta, span.column, span.end_line + delta, span.end_column)


@dataclass(eq=False)
class Entry:
    """One chunk's text, parsed: shared by every place the same text stands."""

    key: tuple[str | None, str]   # the section keyword it is in, and its text
    origin: int
    items: tuple
    syntax: tuple[Diagnostic, ...]
    names: frozenset[str]         # the names of the atoms its statements use
    constants: frozenset[str]     # the object constants its statements name
    core: bool
    height: int                   # the lines it covers
    checked: tuple | None = None  # (reads, what they gave, diagnostics at origin)
    shifted: tuple | None = None  # (delta, items): the items where they last stood

    @property
    def text(self) -> str:
        return self.key[1]


class Source:
    """An .al file's text, parsed and checked incrementally by ``update`` and ``check``."""

    def __init__(self, path: str):
        self.path = path
        self.text = ""
        self.ascii = True
        self.chunks: list[tuple[Entry, int]] = []   # (entry, its first line now)
        self.lines: list[int] = []
        self.sections: list[tuple[str, ast.Span]] = []
        self.entries: dict[tuple, Entry] = {}
        self.signature: Signature | None = None
        self.version = 0               # counts the changes of the core
        self._core_key: tuple | None = None
        self._dependencies: _Dependencies | None = None
        self._whole: tuple | None = None  # (text, document, syntax) of a whole-file parse

    # --- parsing -----------------------------------------------------------

    def update(self, text: str) -> None:
        """Take the file's new text; parse only the chunks whose text is new. Lines
        end where the protocol ends them, at \n, \r\n or \r, and a byte order mark
        is a space: ``ast.lexable``, which keeps every position."""
        text = ast.lexable(text)
        self.text, self.ascii = text, text.isascii()
        masked = mask(text)
        found = headers(masked)
        self.sections = []
        for offset, word in found:
            self.sections.append((word, ast.span_at(self.path, text, offset, len(word))))
        keys, lines = [], []
        start = offset = 0
        first, section, h = 1, None, 0
        for number, row in enumerate(masked.split("\n"), start=1):
            offset += len(row) + 1
            row = row.rstrip()
            if row.endswith(".") and not row.endswith("..") or offset > len(text):
                if start >= len(text) and keys:
                    break
                while h < len(found) and found[h][0] < start:
                    section = found[h][1]
                    h += 1
                keys.append((section, text[start:offset]))
                lines.append(first)
                start, first = offset, number + 1
        old, fresh = self.entries, {}
        pending = []
        for index, key in enumerate(keys):
            entry = fresh.get(key) or old.get(key)
            if entry is None:
                pending.append(index)
            else:
                fresh[key] = entry
        for run in _runs(pending):
            for index, entry in zip(run, self._parse_run([keys[i] for i in run])):
                fresh.setdefault(keys[index], entry)
        if len(pending) >= FREEZE:
            # A large file's ASTs are millions of long-lived objects: left to the
            # collector, each full collection would stall a keystroke for a third
            # of a second. They hold no cycles, so they are still freed once unused.
            gc.collect()
            gc.freeze()
        self.entries = fresh
        self.chunks = [(fresh[key], line) for key, line in zip(keys, lines)]
        self.lines = lines

    def _parse_run(self, keys: list[tuple]) -> list[Entry]:
        """Parse consecutive chunks in one call while they parse cleanly, else one by one."""
        if len(keys) > 1:
            diagnostics = Diagnostics()
            document = parse((keys[0][0] or "") + "\n" + "".join(t for _, t in keys),
                             self.path, diagnostics)
            if not diagnostics.items:
                origins, line = [], 2
                for _, text in keys:
                    origins.append(line)
                    line += text.count("\n")
                buckets: list[list] = [[] for _ in keys]
                for item in document.items:
                    buckets[bisect.bisect_right(origins, item.span.line) - 1].append(item)
                return [self._entry(key, origin, tuple(items), ())
                        for key, origin, items in zip(keys, origins, buckets)]
        entries = []
        for key in keys:
            diagnostics = Diagnostics()
            document = parse((key[0] or "") + "\n" + key[1], self.path, diagnostics)
            entries.append(self._entry(key, 2, document.items, tuple(diagnostics.items)))
        return entries

    def _entry(self, key, origin: int, items: tuple, syntax: tuple) -> Entry:
        text = key[1]
        nodes = [node for item in items for node in ast.walk(item)]
        names = frozenset(node.name for node in nodes if isinstance(node, ast.Atom))
        constants = frozenset(node.name for node in nodes if isinstance(node, ast.Constant))
        height = text.count("\n") + (0 if text.endswith("\n") else 1)
        return Entry(key, origin, items, syntax, names, constants,
                     any(isinstance(i, CORE) for i in items), height)

    # --- reading -----------------------------------------------------------

    @property
    def is_domain(self) -> bool:
        """Whether the file declares sorts, statics, fluents or actions."""
        return any(word in DECLARING for word, _ in self.sections)

    def chunk_at(self, line: int) -> tuple[Entry, int] | None:
        """The chunk that holds a line (1-based), and the line it starts at."""
        index = bisect.bisect_right(self.lines, line) - 1
        return self.chunks[index] if index >= 0 else None

    def line_text(self, line: int) -> str:
        """The text of a line (1-based), without its newline."""
        found = self.chunk_at(line)
        if found is None:
            return ""
        rows = found[0].text.split("\n")
        row = line - found[1]
        return rows[row] if row < len(rows) else ""

    def items(self):
        """(item at its origin, delta, entry) for every statement, in order."""
        for entry, line in self.chunks:
            for item in entry.items:
                yield item, line - entry.origin, entry

    def real(self, entry: Entry, line: int) -> tuple:
        """A chunk's items in the file's coordinates."""
        delta = line - entry.origin
        shifted = entry.shifted   # once: the checker's thread may set it meanwhile
        if shifted is None or shifted[0] != delta:
            shifted = entry.shifted = (delta, shift(entry.items, delta))
        return shifted[1]

    def core_items(self) -> list:
        """The declarations, defaults, CR rules and preferences, in file coordinates."""
        return [item for entry, line in self.chunks if entry.core for item in self.real(entry, line)]

    def syntax(self) -> list[Diagnostic]:
        """The parser's diagnostics, in file coordinates."""
        return [shift(d, line - entry.origin) for entry, line in self.chunks for d in entry.syntax]

    # --- checking ----------------------------------------------------------

    def check(self, domain: "Source | None" = None) -> list[Diagnostic]:
        """Every diagnostic of parse and check for this file: as a domain, or as a
        scenario of ``domain``."""
        found = self.syntax()
        if found and len(self.text) <= WHOLE_PARSE:
            return self._check_whole(domain)
        found += self._check_domain() if domain is None else self._check_scenario(domain)
        return sorted(dict.fromkeys(found), key=Diagnostic.sort_key)

    def _parsed_whole(self) -> tuple[ast.Document, tuple]:
        if self._whole is None or self._whole[0] is not self.text:
            collector = Diagnostics()
            document = parse(self.text, self.path, collector)
            self._whole = (self.text, document, tuple(collector.items))
        return self._whole[1], self._whole[2]

    def _check_whole(self, domain: "Source | None") -> list[Diagnostic]:
        """Parse and check the whole text, as the compiler does."""
        document, syntax = self._parsed_whole()
        collector = Diagnostics(list(syntax))
        if domain is None:
            model = check(document, None, collector)
            # The core may have changed unseen: the next check starts it afresh,
            # and the scenarios of this domain are checked again.
            self.version += 1
            self._core_key = None
        else:
            model = check(ast.Document(domain.path, "", tuple(domain.declarations())), document, collector)
        self.signature = model.signature
        found = [d for d in collector.items if d.span is None or d.span.path == self.path]
        return sorted(dict.fromkeys(found), key=Diagnostic.sort_key)

    def declarations(self) -> list:
        """The core items that a check of the file as a whole would see: the
        whole-file parse's where a chunk has a syntax error (see ``check``)."""
        if len(self.text) <= WHOLE_PARSE and any(entry.syntax for entry, _ in self.chunks):
            return [item for item in self._parsed_whole()[0].items if isinstance(item, CORE)]
        return self.core_items()

    def _check_scenario(self, domain: "Source") -> list[Diagnostic]:
        items = [item for entry, line in self.chunks for item in self.real(entry, line)]
        collector = Diagnostics()
        model = check(ast.Document(domain.path, "", tuple(domain.declarations())),
                      ast.Document(self.path, "", tuple(items)), collector)
        self.signature = model.signature
        return [d for d in collector.items if d.span is None or d.span.path == self.path]

    def _check_domain(self) -> list[Diagnostic]:
        core = [(entry, line) for entry, line in self.chunks if entry.core]
        core_items = [item for entry, line in core for item in self.real(entry, line)]
        core_key = tuple((entry.key, line - entry.origin) for entry, line in core)
        texts_changed = self._core_key is None or \
            tuple(k for k, _ in core_key) != tuple(k for k, _ in self._core_key)
        if core_key != self._core_key:
            self.version += 1
            self._core_key = core_key
        # One check of the core with the laws that need it; a second one only for
        # laws that the first showed to read a part of the signature that changed.
        reads = self._dependencies
        todo = self._invalid(reads, ())
        found, model = self._check_laws(core_items, todo, reads, collect_core=True)
        if texts_changed:
            now = _Dependencies(model.signature)
            if reads is None or now != reads:
                for entry, _ in todo:
                    entry.checked = (now, now.of(entry, bool(entry.checked[2])), entry.checked[2])
                more = self._invalid(now, {id(entry) for entry, _ in todo})
                if more:
                    self._check_laws(core_items, more, now, collect_core=False, model=model)
            self._dependencies = now if reads is None or now != reads else reads
        self.signature = model.signature
        for entry, line in self.chunks:
            if not entry.core and entry.checked[2]:
                found += [shift(d, line - entry.origin) for d in entry.checked[2]]
        return found

    def _invalid(self, reads: "_Dependencies | None", skip) -> list[tuple[Entry, int]]:
        """The first place of each law chunk whose diagnostics do not hold for ``reads``."""
        todo, seen = [], set(skip)
        for entry, line in self.chunks:
            if entry.core or id(entry) in seen:
                continue
            seen.add(id(entry))
            if reads is None or not reads.still_valid(entry):
                todo.append((entry, line))
        return todo

    def _check_laws(self, core_items: list, todo: list, reads, collect_core: bool,
                    model: Model | None = None):
        """Check the core and the ``todo`` chunks; keep each chunk's diagnostics at
        its origin, and give back the core's (if ``collect_core``) and the model.
        Given the ``model`` of the core just checked, only the chunks are checked,
        against its signature."""
        laws = [item for entry, line in todo for item in self.real(entry, line)]
        collector = Diagnostics()
        if model is None:
            model = check(ast.Document(self.path, "", tuple(core_items + laws)), None, collector)
        else:
            check_laws(model, ast.Document(self.path, "", tuple(laws)), collector)
        starts = [line for _, line in todo]
        by_chunk: list[list[Diagnostic]] = [[] for _ in todo]
        found = []
        for diagnostic in collector.items:
            index = bisect.bisect_right(starts, diagnostic.span.line) - 1 if diagnostic.span else -1
            if index >= 0 and diagnostic.span.line < starts[index] + todo[index][0].height:
                by_chunk[index].append(diagnostic)
            elif collect_core:
                found.append(diagnostic)
        for (entry, line), diagnostics in zip(todo, by_chunk):
            read = reads.of(entry, bool(diagnostics)) if reads is not None else None
            entry.checked = (reads, read, tuple(shift(d, entry.origin - line) for d in diagnostics))
        return found, model

    def model_of(self, item, domain: "Source | None" = None) -> Model:
        """A model of the core and one statement (in real coordinates), for the
        sorts of its variables."""
        if domain is None:
            return check(ast.Document(self.path, "", tuple(self.core_items()) + (item,)), None,
                         Diagnostics())
        return check(ast.Document(domain.path, "", tuple(domain.core_items())),
                     ast.Document(self.path, "", (item,)), Diagnostics())


class _Dependencies:
    """What checking a law reads of the signature: the statics, fluents and actions
    it names, the sorts it names or its predicates' arguments have (each with the
    sorts below it and their members, which decide which constants fit where and
    what a variable's sort is), the sorts of the objects it names, and, for a law
    with diagnostics, every name (for `did you mean`)."""

    def __init__(self, signature: Signature):
        self.signature = signature
        self.predicates = signature.predicates
        self.sorts = hash((tuple((s.name, s.parents, s.range) for s in signature.sorts.values()),
                           tuple((c.name, c.sort) for c in signature.constants.values())))
        self.all_names = hash(tuple((p.name, p.kind, p.args) for p in signature.predicates.values()))
        self._below: dict[str, tuple] = {}

    def __eq__(self, other) -> bool:
        return isinstance(other, _Dependencies) and \
            (self.sorts, self.all_names) == (other.sorts, other.all_names)

    __hash__ = None

    def still_valid(self, entry: Entry) -> bool:
        """Whether the entry's diagnostics hold for this signature (and note so)."""
        if entry.checked is None:
            return False
        reads, read, diagnostics = entry.checked
        if reads is self:
            return True
        if reads is None:
            return False
        if read != self.of(entry, bool(diagnostics)):
            return False
        entry.checked = (self, read, diagnostics)
        return True

    def of(self, entry: Entry, reported: bool) -> tuple:
        named, sorts = [], set()
        for name in sorted(entry.names):
            predicate = self.predicates.get(name)
            if predicate is None:
                named.append((name,))
                sorts.add(name)  # a sort used as an atom, or an undeclared name
            else:
                named.append((name, predicate.kind, predicate.args))
                sorts.update(predicate.args)
        constants = self.signature.constants
        objects = tuple((name, constants[name].sort if name in constants else None)
                        for name in sorted(entry.constants))
        below = tuple(self._sort_below(sort) for sort in sorted(sorts))
        return (tuple(named), objects, below,
                (self.sorts, self.all_names) if reported else None)

    def _sort_below(self, name: str) -> tuple:
        """What the checker can ask of one sort: whether it is declared, its range,
        the sorts below it, its members and whether they are all integers."""
        found = self._below.get(name)
        if found is None:
            signature = self.signature
            sort = signature.sorts.get(name)
            found = self._below[name] = (name, None) if sort is None else (
                name, sort.range, tuple(sorted(signature.descendants(name))),
                signature.members(name), signature.is_integer_sort(name))
        return found


def _runs(indices: list[int]):
    """Consecutive indices in runs of at most GROUP."""
    run: list[int] = []
    for index in indices:
        if run and (index != run[-1] + 1 or len(run) == GROUP):
            yield run
            run = []
        run.append(index)
    if run:
        yield run
