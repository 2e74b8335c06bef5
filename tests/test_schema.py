"""Belief schemas in the compiled output: uniqueness detection, variable kinds,
outcomes, calibration files, the manifest against docs/schema.schema.json, and
``alc schema`` through its command line."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

import pytest
from typer.testing import CliRunner

from alc.cli import app
from alc.diagnostics import CompileFailed
from alc.emit import MANIFEST_VERSION
from alc.pipeline import compile_files
from alc.schema import belief_schemas, uniqueness

ROOT = Path(__file__).resolve().parent.parent
RESTAURANT = ROOT / "domains" / "restaurant" / "restaurant.al"
RETURN_DISH = ROOT / "domains" / "restaurant" / "return_dish.al"
SCHEMA = json.loads((ROOT / "docs" / "schema.schema.json").read_text())
runner = CliRunner()


@pytest.fixture(scope="module")
def restaurant():
    return compile_files(RESTAURANT)


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


def codes(failure: CompileFailed) -> list[str]:
    return [d.code for d in failure.diagnostics.sorted()]


# --- uniqueness and variable kinds -------------------------------------------------

def test_uniqueness_constraints_of_the_restaurant(restaurant):
    found = [(u.fluent, u.key, u.values) for u in uniqueness(restaurant.model)]
    assert ("has_location", ("thing",), "place") in found
    assert ("has_location", ("thing",), "room") in found
    assert ("has_location", ("thing",), "floor") in found
    assert ("in_hand", ("robot",), "object") in found
    assert not any(f in ("is_open", "locked", "located") for f, _, _ in found)


@pytest.mark.parametrize("law, unique", [
    ("-f(X, Y2) if f(X, Y1), Y1 != Y2.", True),
    ("-f(X, Y2) if f(X, Y1), Y2 != Y1.", True),
    ("-f(X, Y2) if f(X, Y1), v(Y1), v(Y2), Y1 != Y2.", True),
    ("-f(X, Y2) if f(X, Y1), g(Y1), Y1 != Y2.", False),      # conditional on a fluent
    ("-f(X, Y2) if f(X, Y1).", False),                        # no Y1 != Y2
    ("-f(X, Y) if f(X, Y).", False),
    ("-f(X, Y2) if f(Z, Y1), Y1 != Y2, s(Z).", False),        # a different key
    ("f(X, Y2) if f(X, Y1), Y1 != Y2.", False),               # not a negation
])
def test_what_counts_as_uniqueness(tmp_path, law, unique):
    domain = write(tmp_path, "d.al", f"""
sorts s. v.
objects x : s. y1, y2 : v.
fluents basic f(s, v). basic g(v).
actions agent a(s, v).
laws
  a(X, Y) causes f(X, Y).
  {law}
""")
    found = uniqueness(compile_files(domain).model)
    assert bool(found) is unique


def test_move_schema(restaurant):
    move = belief_schemas(restaurant.model)["move"]
    kinds = {(v["fluent"], v["kind"], v.get("domain", {}).get("sort")) for v in move["variables"]}
    assert kinds == {("has_location", "categorical", "place"), ("has_location", "categorical", "room"),
                     ("has_location", "categorical", "floor"), ("in_hand", "categorical", "object"),
                     ("is_open", "bernoulli", None)}
    # the largest value sort first: a door or area is a place before anything else
    assert [v["domain"]["sort"] for v in move["variables"] if v["fluent"] == "has_location"] == \
        ["place", "room", "floor"]
    assert {d["fluent"] for d in move["derived"]} >= {"can_move"}
    assert move["outcome"]["effects"] == [{"action": "move(R, L)", "literal": "has_location(R, L)",
                                           "negated": False, "if": [],
                                           "source": move["outcome"]["effects"][0]["source"]}]
    assert move["outcome"]["p_success"] == 0.8
    observation = move["variables"][0]["observation"]
    assert observation == {"p_observed_if_true": 0.9, "p_observed_if_false": 0.1}


def test_conditional_effects_and_negated_literals(restaurant):
    schemas = belief_schemas(restaurant.model)
    [open_effect] = schemas["open"]["outcome"]["effects"]
    assert open_effect["literal"] == "is_open(D)" and open_effect["if"] == ["-locked(D)"]
    [putdown] = schemas["putdown"]["outcome"]["effects"]
    assert putdown["negated"] is True


def test_a_fluent_only_partly_covered_keeps_a_residual_bernoulli(tmp_path):
    domain = write(tmp_path, "d.al", """
sorts s. v. w :: v.
objects x : s. y1 : v. y2, y3 : w.
fluents basic f(s, v).
actions agent a(s, v).
laws
  a(X, Y) causes f(X, Y).
  -f(X, Y2) if f(X, Y1), w(Y1), w(Y2), Y1 != Y2.
""")
    variables = belief_schemas(compile_files(domain).model)["a"]["variables"]
    assert [(v["kind"], v.get("residual")) for v in variables] == [("categorical", None), ("bernoulli", True)]


# --- the manifest ------------------------------------------------------------------

def validate(instance, schema, root=SCHEMA, where="$"):
    """A small JSON Schema checker: the keywords docs/schema.schema.json uses."""
    if "$ref" in schema:
        target = root
        for part in schema["$ref"].lstrip("#/").split("/"):
            target = target[part]
        return validate(instance, target, root, where)
    types = {"object": dict, "array": list, "string": str, "boolean": bool, "null": type(None)}
    kind = schema.get("type")
    if kind == "number":
        assert isinstance(instance, (int, float)) and not isinstance(instance, bool), where
    elif kind:
        assert isinstance(instance, types[kind]), f"{where}: {instance!r} is not {kind}"
    if "const" in schema:
        assert instance == schema["const"], where
    if "enum" in schema:
        assert instance in schema["enum"], where
    if "pattern" in schema:
        assert re.search(schema["pattern"], instance), f"{where}: {instance!r}"
    for key, test in (("exclusiveMinimum", lambda v, b: v > b), ("exclusiveMaximum", lambda v, b: v < b),
                      ("minimum", lambda v, b: v >= b), ("maximum", lambda v, b: v <= b)):
        if key in schema:
            assert test(instance, schema[key]), f"{where}: {instance} {key} {schema[key]}"
    for part in schema.get("allOf", []):
        validate(instance, part, root, where)
    if "anyOf" in schema:
        errors = []
        for option in schema["anyOf"]:
            try:
                validate(instance, option, root, where)
                break
            except AssertionError as error:
                errors.append(str(error))
        else:
            raise AssertionError(f"{where}: no option fits: {errors}")
    if isinstance(instance, dict):
        for key in schema.get("required", []):
            assert key in instance, f"{where}: missing {key}"
        properties = schema.get("properties", {})
        extra = schema.get("additionalProperties", True)
        for key, value in instance.items():
            if key in properties:
                validate(value, properties[key], root, f"{where}.{key}")
            elif extra is False:
                raise AssertionError(f"{where}: unexpected key {key}")
            elif isinstance(extra, dict):
                validate(value, extra, root, f"{where}.{key}")
    if isinstance(instance, list) and "items" in schema:
        for index, item in enumerate(instance):
            validate(item, schema["items"], root, f"{where}[{index}]")


def test_manifest_has_a_schema_for_every_action_and_fits_the_json_schema(restaurant):
    manifest = restaurant.manifest()
    assert manifest["version"] == MANIFEST_VERSION and MANIFEST_VERSION.startswith("1.")
    assert set(manifest["schemas"]) == {p.name for p in restaurant.model.signature.actions()}
    assert {"relevance", "state"} <= {p["name"] for p in manifest["program"]["parts"]}
    assert manifest["calibration"]["source"] is None
    validate(manifest, SCHEMA)


def test_the_checker_catches_a_wrong_manifest(restaurant):
    manifest = json.loads(json.dumps(restaurant.manifest()))
    manifest["schemas"]["move"]["variables"][0]["kind"] = "gaussian"
    with pytest.raises(AssertionError):
        validate(manifest, SCHEMA)


def test_output_is_deterministic():
    first, second = compile_files(RESTAURANT, RETURN_DISH), compile_files(RESTAURANT, RETURN_DISH)
    assert first.domain.text == second.domain.text
    assert json.dumps(first.manifest(), sort_keys=True) == json.dumps(second.manifest(), sort_keys=True)


# --- calibration -------------------------------------------------------------------

CALIBRATION = {"commit_threshold": 0.9, "defaults": {"p_observed_if_false": 0.05},
               "fluents": {"has_location": {"p_observed_if_true": 0.7, "prior_confidence": 0.99}},
               "actions": {"move": {"p_success": 0.6}}}


def test_a_json_calibration_overrides_the_defaults(tmp_path):
    path = write(tmp_path, "cal.json", json.dumps(CALIBRATION))
    compiled = compile_files(RESTAURANT, calibration_path=path)
    manifest = compiled.manifest()
    move = manifest["schemas"]["move"]
    location = next(v for v in move["variables"] if v["fluent"] == "has_location")
    door = next(v for v in move["variables"] if v["fluent"] == "is_open")
    assert location["observation"] == {"p_observed_if_true": 0.7, "p_observed_if_false": 0.05}
    assert location["prior_confidence"] == 0.99
    assert door["observation"] == {"p_observed_if_true": 0.9, "p_observed_if_false": 0.05}
    assert move["outcome"]["p_success"] == 0.6
    assert manifest["schemas"]["open"]["outcome"]["p_success"] == 0.8
    assert manifest["calibration"]["commit_threshold"] == 0.9
    assert manifest["calibration"]["source"]["path"] == "cal.json"
    validate(manifest, SCHEMA)


def test_a_toml_calibration_beside_the_domain_is_found(tmp_path):
    pytest.importorskip("tomllib")
    shutil.copy(RESTAURANT, tmp_path / "restaurant.al")
    write(tmp_path, "restaurant.calibration.toml",
          'commit_threshold = 0.9\n[actions.move]\np_success = 0.6\n')
    manifest = compile_files(tmp_path / "restaurant.al").manifest()
    assert manifest["schemas"]["move"]["outcome"]["p_success"] == 0.6
    assert manifest["calibration"]["source"]["path"] == "restaurant.calibration.toml"


@pytest.mark.parametrize("text, code, line", [
    ('{"defaults": {"p_success": 1.5}}', "R102", 1),
    ('{\n  "fluents": {\n    "has_locaton": {}\n  }\n}', "R101", 3),
    ('{"actions": {"move": {"p_sucess": 0.5}}}', "R101", 1),
    ('{"commit_threshold": 0.4}', "R102", 1),
    ('{"defaults": {"p_observed_if_true": 0.1, "p_observed_if_false": 0.2}}', "R102", 1),
    ('{"extra": {}}', "R101", 1),
    ('{"defaults": ', "R101", 1),
    ('[1, 2]', "R101", 1),
])
def test_bad_calibrations_are_diagnosed(tmp_path, text, code, line):
    path = write(tmp_path, "bad.json", text)
    with pytest.raises(CompileFailed) as failure:
        compile_files(RESTAURANT, calibration_path=path)
    [diagnostic] = failure.value.diagnostics.sorted()
    assert diagnostic.code == code
    assert diagnostic.span.path == str(path) and diagnostic.span.line == line


# --- alc schema --------------------------------------------------------------------

def test_alc_schema_text():
    result = runner.invoke(app, ["schema", str(RESTAURANT), "--action", "move"])
    assert result.exit_code == 0, result.output
    assert "agent action move(robot, location): p(success) 0.8" in result.stdout
    assert "categorical has_location(thing, _) over place + none" in result.stdout
    assert "pickup" not in result.stdout


def test_alc_schema_json_matches_the_manifest(restaurant):
    result = runner.invoke(app, ["schema", str(RESTAURANT), "--format", "json"])
    assert result.exit_code == 0
    data = json.loads(result.stdout)
    assert data["version"] == MANIFEST_VERSION
    assert data["schemas"] == json.loads(json.dumps(restaurant.manifest()["schemas"]))


def test_alc_schema_unknown_action_and_bad_calibration(tmp_path):
    result = runner.invoke(app, ["schema", str(RESTAURANT), "--action", "mvoe"])
    assert result.exit_code == 1 and "R103" in result.output and "`move`" in result.output
    bad = write(tmp_path, "bad.json", '{"defaults": {"p_success": 2}}')
    result = runner.invoke(app, ["schema", str(RESTAURANT), "--calibration", str(bad), "--format", "json"])
    assert result.exit_code == 1
    assert [d["code"] for d in json.loads(result.stdout)] == ["R102"]
