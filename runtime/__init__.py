"""The runtime: belief over the part of the domain relevant to each planned action.

It reads only the artifact that ``alc compile`` writes, the manifest JSON and the
ASP program beside it, and never imports the compiler:

    manifest   -> load(path): the programs, the belief schemas, the format check
    transition -> from_history / from_states: relevant objects and fluents of a
                  transition, their values before and their expected values after
    belief     -> instantiate(schema, transition), then predict, update, observe
    commit     -> commit(belief): obs(...) facts for the ASP history; accepts(...)

See docs/runtime.md.
"""

from alc.runtime.belief import Belief, Observations, instantiate
from alc.runtime.commit import accepts, commit
from alc.runtime.manifest import Manifest, ManifestError, Schema, load
from alc.runtime.transition import SolveError, Transition, from_history, from_states

__all__ = ["Belief", "Manifest", "ManifestError", "Observations", "Schema", "SolveError",
           "Transition", "accepts", "commit", "from_history", "from_states", "instantiate", "load"]
