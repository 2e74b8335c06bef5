"""Bounds that the command line declares and the checker enforces, kept apart from
alc.check so that reading a command line imports no compiler."""

# The most steps a history may run to (H103), and a plan may take (`--max-steps`,
# lint's max-steps): every step is grounded, and an observation at step
# 1,000,000,000 ran out of memory, one at step 1,000 took over 120 s to explain.
MAX_STEPS = 1000
