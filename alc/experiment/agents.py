"""The agent of each system, made by ``alc.runtime.make_agent``.

SHIM, to be dropped at merge: until ``make_agent`` lands in alc.runtime (with
the greedy probabilistic policy ``prob`` of runtime/greedy.py), this module
defines it as a thin wrapper over ``Agent`` for ``mixed`` and ``asp`` that
refuses ``prob``. Once alc.runtime has its own, that one is used.
"""

from __future__ import annotations

try:
    from alc.runtime import make_agent
except ImportError:   # pragma: no cover - until the factory lands in main
    def make_agent(artifact, policy: str, **settings):
        """The agent of ``policy`` for a loaded artifact: mixed or asp (prob is not here yet)."""
        from alc.runtime import Agent

        if policy == "prob":
            raise NotImplementedError("the greedy probabilistic policy `prob` is not in alc.runtime yet")
        return Agent(artifact, policy=policy, **settings)

__all__ = ["make_agent"]
