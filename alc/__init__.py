"""alc: AL system descriptions compiled to clingo ASP, with belief schemas for a
probabilistic runtime."""

__version__ = "0.1.0"
