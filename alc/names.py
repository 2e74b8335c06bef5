"""The names the compiler writes into every program and the solver and runtime read.

A leaf module (no imports): the runtime reads compiled programs without loading
the compiler, so the names both sides share live here.
"""

HOLDS, OCCURS, UNIQUE, MOVED = "alc_holds_", "alc_occurs_", "alc_unique_", "alc_moved_"
NEVER = "alc_never_"
APPLICATION = "alc_appl"      # alc_appl(R): CR rule or default instance R is applied
EXOGENOUS_APPLICATION = "alc_exogenous"   # alc_appl(alc_exogenous(A, I)): A assumed at I
NOW = "alc_now"               # alc_now(N): the history's current step
# The step parameter of the compiled program's parts, `#program step(alc_t).`:
# gringo puts the step for every constant of that name in the part, so it is
# one that no AL name can be.
STEP = "alc_t"
