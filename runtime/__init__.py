"""The runtime: belief over the part of the domain relevant to each planned action.

It reads only the artifact that ``alc compile`` writes, the manifest JSON and the
ASP program beside it, and never imports the compiler:

    manifest   -> load(path): the programs, the belief schemas, the format check
    transition -> from_history / from_states: relevant objects and fluents of a
                  transition, their values before and their expected values after
    belief     -> instantiate(schema, transition), then predict, update, observe
    commit     -> commit(belief): obs(...) facts for the ASP history; accepts(...)
    interface  -> World: what an agent needs of a world (execute, look, scene)
    history    -> History: the scenario's history extended as the agent acts
    agent      -> Agent: plans, executes each action with a belief, commits, explains
    run        -> run(agent, world): the loop, its events and its journal

See docs/runtime.md.
"""

from alc.runtime.agent import Agent, Metrics, make_agent
from alc.runtime.belief import Belief, Observations, instantiate
from alc.runtime.commit import accepts, commit
from alc.runtime.interface import Executed, Looked, World
from alc.runtime.manifest import Manifest, ManifestError, Schema, load
from alc.runtime.run import Event, JournalError, Trace, run
from alc.errors import AlcError, NoAnswerSet, SolveError
from alc.runtime.transition import Transition, from_history, from_states

__all__ = ["AlcError", "Agent", "Belief", "Event", "Executed", "JournalError", "Looked", "Manifest", "ManifestError",
           "Metrics", "NoAnswerSet", "Observations", "Schema", "SolveError", "Trace", "Transition", "World", "accepts",
           "commit", "from_history", "from_states", "instantiate", "load", "make_agent", "run"]
