"""Paired experiments of the three systems (mixed, asp, prob): the paper's Table 1 and beyond.

    tasks    -> read(path): the task file (TOML), checked with located diagnostics
    maps     -> the domain file's own map, or a generated one of N areas
    trials   -> draw(config, map, seed, i): the agent's scenario and the world's truth
    execute  -> run_one(unit): one system on one trial; errors recorded, not raised
    store    -> runs.csv (appended as runs finish; resumed) and config.json
    stats    -> McNemar, Wilcoxon, Holm, bootstrap (scipy imported where needed)
    report   -> table1.md and table1.json
    plots    -> PNGs (matplotlib, imported where needed)
    command  -> `alc experiment`

See docs/experiment.md.
"""
