"""A planning benchmark suite of domains alc does not ship, each written in AL
and as a hand-written incremental clingo encoding (bench/bench_suite.py runs it)."""
