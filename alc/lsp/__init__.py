"""`alc lsp`: a Language Server Protocol server for .al files, over stdio.

    source.py    one file held incrementally: statements parsed and checked once
                 while their text and what they depend on stay the same
    features.py  hover, definition, completion and the outline, in alc's positions
    server.py    pygls: documents, diagnostics, domains of scenarios, lint, positions

docs/editors.md tells how to use it from VS Code and Neovim.
"""

from alc.lsp.server import make_server, serve
from alc.lsp.source import Source

__all__ = ["Source", "make_server", "serve"]
