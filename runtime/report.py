"""A run's events as a reader follows them: one line per event, as the paper's
Example 1 trace reads (``describe``), or one JSON object per line."""

from __future__ import annotations

from alc.runtime.run import Event


def describe(event: Event) -> str | None:
    """The line a person reads for ``event`` (None for events that only a journal
    needs: each look, the checkpoints)."""
    data, step = event.data, event.step
    kind = event.kind
    if kind == "start":
        parts = [f"policy {data.get('policy')}", f"threshold {data.get('threshold'):g}"]
        if data.get("world"):
            parts.insert(0, f"world {data['world']}")
        if data.get("seed") is not None:
            parts.insert(1, f"seed {data['seed']}")
        return f"run {data.get('artifact', '')}: " + ", ".join(parts)
    if kind == "resume":
        return f"resumed at step {data['from_step']}"
    if kind == "plan":
        head = "replan" if data["replan"] else "plan"
        why = f" ({data['reason']})" if data["replan"] else ""
        return f"step {step}: {head}{why}: " + ", ".join(data["actions"]) + f" ({data['length']} steps)"
    if kind == "execute":
        return f"step {step}: {data['action']} ({data['seconds']:g} s)"
    if kind == "belief":
        beliefs = ", ".join(f"{atom} {p:.2f}" for atom, p in data["expected"].items())
        attempt = f" of attempt {data['attempt']}" if data["attempt"] > 1 else ""
        return (f"  after {data['looks']} look(s){attempt}, belief in the expected outcome: "
                + (beliefs or "(nothing expected to change)"))
    if kind == "commit":
        wrong = data.get("wrong") or []
        note = f"  ({len(wrong)} contradicted by the world)" if wrong else ""
        return "  commit " + " ".join(data["facts"]) + note
    if kind == "scene":
        seen = [atom for atom, was in data["seen"].items() if was]
        return f"step {step}: in view: " + ", ".join(seen) if seen else None
    if kind == "choose":
        return f"step {step}: choose {data['action']} (distance to the goal {data['distance']:g}, " \
               f"{data['candidates']} executable)"
    if kind == "revise":
        return f"  revise the most likely state: {data['atom']} {'true' if data['value'] else 'false'}"
    if kind == "failed":
        return f"step {step}: {data['action']} taken back: {data['message']}"
    if kind == "inconsistent":
        return f"step {step}: inconsistent: {data['message']}"
    if kind == "explanation":
        alternatives = ["; ".join(items) or "nothing unexpected" for items in data["alternatives"]]
        chosen = ", ".join(data["chosen"])
        lines = [f"  explained by {chosen}" if chosen else "  explanation"]
        lines += [f"    {i}. {text}" for i, text in enumerate(alternatives, 1)]
        return "\n".join(lines)
    if kind == "stop":
        metrics = data["metrics"]
        world = {True: "holds", False: "does NOT hold", None: "unknown"}[data["goal_in_world"]]
        return (f"{data['outcome']}: {data['message']}; the goal in the world: {world}\n"
                f"  {metrics['actions']} actions ({metrics['attempts']} attempts), {metrics['looks']} looks, "
                f"{metrics['commits']} commits ({metrics['wrong_commits']} wrong), {metrics['replans']} replans, "
                f"{metrics['diagnoses']} diagnoses; {metrics['world_seconds']:g} s in the world")
    return None
