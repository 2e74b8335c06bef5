"""The names the compiler writes into every program and the solver and runtime read.

A leaf module (no imports): the runtime reads compiled programs without loading
the compiler, so the names both sides share live here.
"""

HOLDS, OCCURS, UNIQUE, MOVED = "alc_holds_", "alc_occurs_", "alc_unique_", "alc_moved_"
NEVER = "alc_never_"
SETTLED = "alc_settled_"    # alc_settled_N(K.., 0): a value of uniqueness law N is known for keys K
UNSETTLED = "alc_unsettled_"   # alc_unsettled_N(K.., 0): the keys K of law N that are not
AWARE = "alc_aware_"         # alc_aware_f_K(X.., 0): the values of f that awareness gives a value, by rule
KNOWN = "alc_known"           # alc_known(F, 0): F holds at step 0 in every answer set
APPLICATION = "alc_appl"      # alc_appl(R): CR rule or default instance R is applied
EXOGENOUS_APPLICATION = "alc_exogenous"   # alc_appl(alc_exogenous(A, I)): A assumed at I
NOW = "alc_now"               # alc_now(N): the history's current step
SETTLING = "alc_settling"     # while true, the planner chooses no agent action
# The step parameter of the compiled program's parts, `#program step(alc_t).`:
# gringo puts the step for every constant of that name in the part, so it is
# one that no AL name can be.
STEP = "alc_t"
