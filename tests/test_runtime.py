"""The runtime: loading the artifact, transitions, Bayesian updates against
posteriors computed by hand, and committed facts against the compiled program.

Hand computations use p(observed | true) = 0.9, p(observed | false) = 0.1,
prior_confidence 0.95 and p_success 0.8 (the default calibration).
"""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path
from types import MappingProxyType

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from alc import runtime
from alc.runtime.manifest import Family, ManifestError, Schema
from alc.runtime.transition import Transition

ROOT = Path(__file__).resolve().parent.parent
RESTAURANT = ROOT / "domains" / "restaurant" / "restaurant.al"
RETURN_DISH = ROOT / "domains" / "restaurant" / "return_dish.al"
PLAN = [("move(rob1,a2)", 0), ("move(rob1,d2)", 1), ("open(rob1,d2)", 2), ("move(rob1,a3)", 3),
        ("putdown(rob1,ds1)", 4)]
HIT, FALSE_ALARM, CONFIDENCE, SUCCESS = 0.9, 0.1, 0.95, 0.8


@pytest.fixture(scope="module")
def artifact(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("artifact")
    result = subprocess.run([sys.executable, "-m", "alc", "compile", str(RESTAURANT), str(RETURN_DISH),
                             "-o", str(folder)], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    return folder / "restaurant.json"


@pytest.fixture(scope="module")
def manifest(artifact):
    return runtime.load(artifact)


@pytest.fixture(scope="module")
def transitions(manifest):
    return runtime.from_history(manifest, PLAN)


def move_belief(manifest, transitions):
    return runtime.instantiate(manifest.schema("move(rob1,a2)"), transitions[0])


# --- the artifact ----------------------------------------------------------------------

def test_load_reads_the_schemas_and_programs(manifest):
    assert manifest.version.startswith("1.")
    assert manifest.commit_threshold == 0.85
    assert set(manifest.schemas) >= {"move", "open", "pickup", "putdown"}
    assert "#program relevance(alc_t)." in manifest.program_text()
    assert len(manifest.programs()) == 2
    move = manifest.schema("move")
    assert [f.kind for f in move.families if f.fluent == "has_location"] == ["categorical"] * 3
    assert move.p_success == SUCCESS


@pytest.mark.parametrize("version", ["2.0", "0.9", "x"])
def test_another_major_version_is_refused_clearly(artifact, tmp_path, version):
    data = json.loads(artifact.read_text())
    data["version"] = version
    (tmp_path / "m.json").write_text(json.dumps(data))
    with pytest.raises(ManifestError, match=rf"version {version}.*reads only version 1\.x"):
        runtime.load(tmp_path / "m.json")


def test_a_manifest_without_schemas_or_not_a_manifest_is_refused(artifact, tmp_path):
    data = json.loads(artifact.read_text())
    data["version"] = "1.0"
    (tmp_path / "old.json").write_text(json.dumps(data))
    with pytest.raises(ManifestError, match="no belief schemas"):
        runtime.load(tmp_path / "old.json")
    (tmp_path / "other.json").write_text(json.dumps({"format": "something"}))
    with pytest.raises(ManifestError, match="not an alc manifest"):
        runtime.load(tmp_path / "other.json")
    with pytest.raises(ManifestError, match="has no belief schema for `fly`"):
        runtime.load(artifact).schema("fly")


def test_the_runtime_does_not_import_the_compiler(artifact):
    script = f"""
import sys
from alc import runtime
m = runtime.load({str(artifact)!r})
[t] = runtime.from_history(m, [("move(rob1,a2)", 0)])
b = runtime.instantiate(m.schema("move"), t).predict().observe("has_location(rob1,a2)", True)
assert runtime.accepts(m, [("move(rob1,a2)", 0)], runtime.commit(b))
front = {"lark", "jinja2", "alc.parse", "alc.check", "alc.declare", "alc.lower", "alc.emit", "alc.pipeline",
         "alc.relevance", "alc.schema", "alc.explain", "alc.cli"}
leaked = sorted(name for name in sys.modules if name in front or name.split(".")[0] in front)
assert not leaked, leaked
"""
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=ROOT)
    assert result.returncode == 0, result.stderr


# --- transitions -------------------------------------------------------------------------

def test_transition_of_the_first_move(transitions):
    first = transitions[0]
    assert first.objects == {"rob1", "a1", "a2", "d2", "ds1"}
    assert first.before["has_location(rob1,a1)"] is True and first.before["is_open(d2)"] is False
    assert first.expected()["has_location(rob1,a2)"] is True
    assert first.expected()["has_location(ds1,a2)"] is True      # carried
    assert first.members["place"] == {"a1", "a2", "d2"}


def test_unknown_values_are_none(manifest):
    # Nothing in return_dish says whether the robot has located p1.
    _, search = runtime.from_history(manifest, [("move(rob1,a2)", 0), ("search_person(rob1,a2)", 1)])
    assert search.before["located(rob1,p1)"] is None
    assert search.after["located(rob1,p1)"] is True


def test_from_states_agrees_with_the_history(manifest, transitions):
    s1 = ["has_location(rob1,a1)", "in_hand(rob1,ds1)", "has_location(t1,a1)", "has_location(t2,a4)",
          "has_location(c1,a2)", "has_location(p1,a2)"]
    s2 = ["has_location(rob1,a2)"] + s1[1:]
    given = runtime.from_states(manifest, s1, ["move(rob1,a2)"], s2)
    first = transitions[0]
    assert (given.objects, given.fluents) == (first.objects, first.fluents)
    # The history leaves located(rob1, p1) unknown; the given state says it is false.
    assert {k: v for k, v in given.before.items() if first.before[k] is not None} == \
        {k: v for k, v in first.before.items() if v is not None}


def test_a_run_s_one_session_reads_each_transition_as_the_whole_history_does(manifest, transitions):
    # HistorySession grows one control a step at a time; from_history grounds the
    # history again for each transition: the same relevant parts and values, with
    # commits taken in as constraints, including one that decides what the history
    # left open (located(rob1, p1)), which from_history reads as an obs fact.
    from alc.runtime.history import Record
    from alc.runtime.transition import HistorySession

    committed = Record("located(rob1,p1)", 2, False)
    session = HistorySession(manifest, manifest.programs(), 0)
    for action, step in PLAN:
        if step == 2:
            session.observe([committed])
        got = session.transition(action)
        facts = "#program base.\n" + committed.fact() + "\n" if step >= 2 else ""
        [*_, expected] = runtime.from_history(manifest, PLAN[:step + 1], manifest.programs() + [facts])
        assert got == expected, action
        if step < 2:
            assert got == transitions[step]
    assert session.now == len(PLAN)
    # Until the commit, located(rob1, p1) is open: the answer sets differ and the
    # relevance part is ground in the session; from it on they agree, and the
    # relevant part is read off the two states as facts. Both ways were compared.
    assert session.read_off_states == len(PLAN) - 2
    with pytest.raises(runtime.NoAnswerSet):
        HistorySession(manifest, manifest.programs(), 0).transition("move(rob1,a4)")
    # A commit the history contradicts (the robot holds ds1 from the start) leaves
    # no answer set for the next transition.
    contradicted = HistorySession(manifest, manifest.programs(), 0)
    contradicted.transition("move(rob1,a2)")
    contradicted.observe([Record("in_hand(rob1,ds1)", 1, False)])
    with pytest.raises(runtime.NoAnswerSet):
        contradicted.transition("move(rob1,d2)")


def test_actions_that_cannot_happen_are_an_error(manifest):
    with pytest.raises(runtime.NoAnswerSet):
        runtime.from_history(manifest, [("move(rob1,a4)", 0)])


# --- belief: instantiation -----------------------------------------------------------------

def test_belief_of_the_first_move(manifest, transitions):
    belief = move_belief(manifest, transitions)
    assert belief.atoms == ("is_open(d2)",)
    assert belief.keys == ("has_location(ds1)@place", "has_location(rob1)@place", "in_hand(rob1)@object")
    assert belief.size == 11       # 1 + (3 places + none) * 2 + (ds1 + none)
    assert belief.probability("is_open(d2)") == pytest.approx(1 - CONFIDENCE)
    assert belief.distribution("has_location(rob1)@place") == pytest.approx(
        {"has_location(rob1,a1)": 0.95, "has_location(rob1,a2)": 0.05 / 3,
         "has_location(rob1,d2)": 0.05 / 3, None: 0.05 / 3})
    with pytest.raises(KeyError, match="not relevant"):
        belief.probability("has_location(t2,a4)")


def test_predict_applies_the_outcome_model_only_to_what_changes(manifest, transitions):
    belief = move_belief(manifest, transitions).predict()
    # 0.8 on the expected place, 0.2 times the prior elsewhere
    assert belief.distribution("has_location(rob1)@place") == pytest.approx(
        {"has_location(rob1,a1)": 0.2 * 0.95, "has_location(rob1,a2)": 0.8 + 0.2 * 0.05 / 3,
         "has_location(rob1,d2)": 0.2 * 0.05 / 3, None: 0.2 * 0.05 / 3})
    assert belief.probability("in_hand(rob1,ds1)") == pytest.approx(0.95)      # unchanged
    assert belief.probability("is_open(d2)") == pytest.approx(0.05)


# --- belief: Bayes' rule against hand computations ------------------------------------------

def toy(before: dict, after: dict | None = None, categorical: bool = True) -> runtime.Belief:
    """A belief over f(k, v1..v3) (categorical) and g (Bernoulli), built directly."""
    families = [Family("g", "bernoulli", (), (), None, HIT, FALSE_ALARM, CONFIDENCE)]
    if categorical:
        families.insert(0, Family("f", "categorical", ("s", "s"), ("s",), "v",
                                  HIT, FALSE_ALARM, CONFIDENCE))
    schema = Schema("a", "agent", (), ("f", "g"), tuple(families), (), SUCCESS)
    fluents = ("f(k,v1)", "f(k,v2)", "f(k,v3)", "g")
    transition = Transition(0, ("a",), frozenset({"k", "v1", "v2", "v3"}), fluents,
                            MappingProxyType(before), MappingProxyType(after or before),
                            MappingProxyType({"s": frozenset({"k"}), "v": frozenset({"v1", "v2", "v3"})}))
    return runtime.instantiate(schema, transition)


def test_bernoulli_eq_9_by_hand():
    belief = toy({"g": None})
    assert belief.probability("g") == 0.5
    seen = belief.observe("g", True)
    assert seen.probability("g") == pytest.approx(0.9 * 0.5 / (0.9 * 0.5 + 0.1 * 0.5))        # 0.9
    assert seen.observe("g", True).probability("g") == pytest.approx(0.81 / 0.82)              # 0.98780
    assert seen.observe("g", False).probability("g") == pytest.approx(0.5)                    # back
    known = toy({"g": True})
    assert known.observe("g", False).probability("g") == pytest.approx(0.095 / (0.095 + 0.045))  # 0.67857


def test_categorical_analogue_by_hand():
    belief = toy({"f(k,v1)": True, "f(k,v2)": False, "f(k,v3)": False, "g": None})
    prior = [0.95, 0.05 / 3, 0.05 / 3, 0.05 / 3]
    assert list(belief.distribution("f(k)@v").values()) == pytest.approx(prior)
    seen = belief.observe("f(k,v2)", True)
    weights = [0.95 * 0.1, 0.05 / 3 * 0.9, 0.05 / 3 * 0.1, 0.05 / 3 * 0.1]
    expected = [w / sum(weights) for w in weights]                  # 0.83824, 0.13235, 0.01471, 0.01471
    assert list(seen.distribution("f(k)@v").values()) == pytest.approx(expected)
    assert expected[0] == pytest.approx(0.838235, abs=1e-6)
    missed = belief.observe("f(k,v1)", False)
    weights = [0.95 * 0.1, 0.05 / 3 * 0.9, 0.05 / 3 * 0.9, 0.05 / 3 * 0.9]
    assert list(missed.distribution("f(k)@v").values()) == pytest.approx([w / sum(weights) for w in weights])


def test_unknown_categorical_prior_is_uniform_over_what_is_possible():
    belief = toy({"f(k,v1)": None, "f(k,v2)": False, "f(k,v3)": None, "g": None})
    # v1, v3 and none share 0.95, v2 (known false) has 0.05
    assert list(belief.distribution("f(k)@v").values()) == pytest.approx([0.95 / 3, 0.05, 0.95 / 3, 0.95 / 3])
    nothing = toy({"f(k,v1)": None, "f(k,v2)": None, "f(k,v3)": None, "g": None})
    assert list(nothing.distribution("f(k)@v").values()) == pytest.approx([0.25] * 4)


def test_a_batch_is_the_product_of_its_observations():
    belief = toy({"f(k,v1)": True, "f(k,v2)": False, "f(k,v3)": False, "g": None})
    pairs = [("g", True), ("f(k,v2)", True), ("g", False), ("f(k,v3)", False), ("f(k,v2)", True)]
    batched = belief.update(belief.resolve(pairs))
    one_by_one = belief
    for atom, seen in pairs:
        one_by_one = one_by_one.observe(atom, seen)
    assert np.allclose(batched.p, one_by_one.p) and np.allclose(batched.q, one_by_one.q)
    assert belief.probability("g") == 0.5          # never changed in place


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(["g", "f(k,v1)", "f(k,v2)", "f(k,v3)"]), st.booleans()),
                max_size=400))
def test_updates_match_a_plain_python_reference(observations):
    belief = toy({"f(k,v1)": True, "f(k,v2)": False, "f(k,v3)": False, "g": None})
    p, q = 0.5, [0.95, 0.05 / 3, 0.05 / 3, 0.05 / 3]
    for atom, seen in observations:
        lt, lf = (HIT, FALSE_ALARM) if seen else (1 - HIT, 1 - FALSE_ALARM)
        if atom == "g":
            p = lt * p / (lt * p + lf * (1 - p))
        else:
            index = int(atom[-2]) - 1
            q = [v * (lt if i == index else lf) for i, v in enumerate(q)]
            q = [v / sum(q) for v in q]
    batched = belief.update(belief.resolve(observations))
    assert batched.probability("g") == pytest.approx(p, abs=1e-9)
    assert list(batched.distribution("f(k)@v").values()) == pytest.approx(q, abs=1e-9)


def test_long_streams_stay_finite():
    belief = toy({"g": None}, categorical=False)
    many = belief.resolve([("g", True)] * 20_000 + [("g", False)] * 100)
    assert belief.update(many).probability("g") == pytest.approx(1.0)
    cat = toy({"f(k,v1)": None, "f(k,v2)": None, "f(k,v3)": None, "g": None})
    streamed = cat.update(cat.resolve([("f(k,v3)", True)] * 20_000))
    assert np.isfinite(streamed.q).all() and streamed.probability("f(k,v3)") == pytest.approx(1.0)


# --- committing --------------------------------------------------------------------------

def test_confirmed_move_commits_the_new_place_only(manifest, transitions):
    belief = move_belief(manifest, transitions).predict().observe("has_location(rob1,a2)", True)
    # 0.80333 * 0.9 against the rest * 0.1: 0.97352, above 0.85
    assert belief.probability("has_location(rob1,a2)") == pytest.approx(
        0.80333333 * 0.9 / (0.80333333 * 0.9 + 0.19666667 * 0.1), abs=1e-6)
    assert runtime.commit(belief) == ("obs(has_location(rob1,a2),true,1).",)
    # nothing crosses before an observation, and in_hand (0.95 throughout) is not re-committed
    assert runtime.commit(move_belief(manifest, transitions).predict()) == ()


def test_committed_facts_that_agree_are_accepted(manifest, transitions):
    belief = move_belief(manifest, transitions).predict()
    belief = belief.observe("has_location(rob1,a2)", True).observe("has_location(ds1,a2)", True)
    belief = belief.observe("is_open(d2)", False)
    facts = runtime.commit(belief)
    assert "obs(has_location(ds1,a2),true,1)." in facts
    assert runtime.accepts(manifest, PLAN[:1], facts)
    assert consistent_with_alc(facts, PLAN[:1])


def test_committed_facts_that_contradict_the_outcome_are_inconsistent(manifest, transitions):
    belief = move_belief(manifest, transitions).predict()
    for _ in range(3):        # the robot keeps seeing itself at a1: the move failed
        belief = belief.observe("has_location(rob1,a1)", True)
    facts = runtime.commit(belief)
    assert facts == ("obs(has_location(rob1,a1),true,1).",)
    assert not runtime.accepts(manifest, PLAN[:1], facts)
    assert not consistent_with_alc(facts, PLAN[:1])


def test_a_dropped_dish_commits_a_negative_literal(manifest, transitions):
    belief = move_belief(manifest, transitions).predict()
    for _ in range(3):
        belief = belief.observe("in_hand(rob1,ds1)", False)
    facts = runtime.commit(belief)
    assert facts == ("obs(in_hand(rob1,ds1),false,1).",)
    assert not runtime.accepts(manifest, PLAN[:1], facts)


def test_commits_along_the_whole_plan_are_accepted(manifest, transitions):
    facts = []
    for (action, step), transition in zip(PLAN, transitions):
        belief = runtime.instantiate(manifest.schema(action), transition).predict()
        for atom, value in sorted(transition.expected().items()):
            if atom in belief.index:
                belief = belief.observe(atom, value).observe(atom, value)
        facts += runtime.commit(belief)
    assert "obs(is_open(d2),true,3)." in facts and "obs(in_hand(rob1,ds1),false,5)." in facts
    assert runtime.accepts(manifest, PLAN, facts)


def consistent_with_alc(facts, actions) -> bool:
    """An independent check through the compiler's own solver."""
    from alc.pipeline import compile_files
    from alc.solve import Mode, Session

    compiled = compile_files(RESTAURANT, RETURN_DISH)
    extra = "#program base.\n" + "".join(f"hpd({a}, {s}).\n" for a, s in actions) + "\n".join(facts) + "\n"
    session = Session(compiled.programs(), Mode(restoring=True), extra=extra)
    session.grow(max(s for _, s in actions) + 1)
    return bool(session.models())


# --- docs/runtime.md ----------------------------------------------------------------------

def doc_blocks(lang: str) -> list[str]:
    text = (ROOT / "docs" / "runtime.md").read_text(encoding="utf-8")
    return [m.group(1) for m in re.finditer(rf"^```{lang}\n(.*?)^```$", text, flags=re.M | re.S)]


def test_docs_console_block_is_what_alc_prints(monkeypatch):
    from typer.testing import CliRunner

    from alc.cli import app

    monkeypatch.chdir(ROOT)
    [block] = doc_blocks("console")
    command, *expected = block.splitlines()
    assert command.startswith("$ alc ")
    result = CliRunner().invoke(app, command[len("$ alc "):].split())
    assert result.exit_code == 0 and result.stdout.splitlines() == expected


def test_docs_calibration_block_is_valid(tmp_path):
    from alc.pipeline import compile_files

    [block] = doc_blocks("json")
    (tmp_path / "cal.json").write_text(block)
    schemas = compile_files(RESTAURANT, calibration_path=tmp_path / "cal.json").manifest()["schemas"]
    assert schemas["move"]["outcome"]["p_success"] == 0.7


def test_docs_python_blocks_run(tmp_path, monkeypatch):
    """Every python block of docs/runtime.md, in order, in a folder with the
    artifacts its examples name and the repository's domains/."""
    for folder in ("restaurant", "rd"):
        result = subprocess.run([sys.executable, "-m", "alc", "compile", str(RESTAURANT), str(RETURN_DISH),
                                 "-o", str(tmp_path / "build" / folder)], capture_output=True, text=True)
        assert result.returncode == 0, result.stderr
    (tmp_path / "domains").symlink_to(ROOT / "domains")
    monkeypatch.chdir(tmp_path)
    blocks = doc_blocks("python")
    assert len(blocks) >= 3
    namespace: dict = {}
    for block in blocks:
        exec(compile(block, "docs/runtime.md", "exec"), namespace)
    assert namespace["trace"].outcome == "reached" and namespace["trace"].goal_in_world is True


# --- the runtime trusts no artifact (issue 14, item 5) ---------------------------------------

def _tampered(artifact: Path, tmp_path: Path, change) -> Path:
    """A copy of the artifact's folder with its manifest changed by ``change``."""
    folder = tmp_path / "copy"
    folder.mkdir(exist_ok=True)
    for path in artifact.parent.iterdir():
        (folder / path.name).write_bytes(path.read_bytes())
    data = json.loads(artifact.read_text())
    change(data)
    (folder / artifact.name).write_text(json.dumps(data))
    return folder / artifact.name


def _set(path: list, value):
    def change(data):
        node = data
        for key in path[:-1]:
            node = node[key]
        node[path[-1]] = value
    return change


@pytest.mark.parametrize("path,value", [
    (["version"], "1." + "9" * 5000),
    (["schemas"], []),
    (["schemas"], None),
    (["calibration", "commit_threshold"], float("nan")),
    (["calibration", "commit_threshold"], 2),
    (["program", "path"], "/etc/hostname"),
    (["program", "path"], "../restaurant.lp"),
    (["program", "sha256"], "0" * 63),
    (["relevance", "fluent"], "x). #script (python) "),
    (["signature", "sorts"], None),
    (["reasoning", "restoring"], "yes"),
])
def test_a_malformed_manifest_is_one_clear_error(artifact, tmp_path, path, value):
    tampered = _tampered(artifact, tmp_path, _set(path, value))
    with pytest.raises(ManifestError) as raised:
        runtime.load(tampered).programs()
    assert len(str(raised.value)) < 400


@pytest.mark.parametrize("probability", [1, 0, 2, -1, float("nan")])
def test_a_probability_outside_zero_and_one_is_refused(artifact, tmp_path, probability):
    def change(data):
        data["schemas"]["move"]["variables"][0]["observation"]["p_observed_if_true"] = probability
    with pytest.raises(ManifestError, match="p_observed_if_true"):
        runtime.load(_tampered(artifact, tmp_path, change))


def test_a_program_changed_after_compiling_is_refused_when_read(artifact, tmp_path):
    tampered = _tampered(artifact, tmp_path, lambda data: None)
    manifest = runtime.load(tampered)
    with open(tampered.parent / "restaurant.lp", "a") as program:
        program.write("goal(0).\n")
    with pytest.raises(ManifestError, match="sha256"):
        manifest.program_text()


def test_a_link_out_of_the_folder_is_refused(artifact, tmp_path):
    outside = tmp_path / "elsewhere.lp"
    outside.write_text("% not alc's\n")
    tampered = _tampered(artifact, tmp_path, _set(["program", "path"], "linked.lp"))
    (tampered.parent / "linked.lp").symlink_to(outside)
    with pytest.raises(ManifestError, match="out of the manifest's folder"):
        runtime.load(tampered)
