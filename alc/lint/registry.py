"""The lint rules' codes and names, added to alc's one registry of diagnostics.

W1xx declarations and their use, W2xx the shape of laws, W3xx what clingo finds in
the domain's states, W4xx defaults, exogenous actions and goals, W5xx scenarios
that have no plan or no consistent history. Each rule has a page in docs/lint.md;
a retired code is never reused.
"""

from __future__ import annotations

from alc.diagnostics import CODES, WARNING, Rule, register

LINT_RULES = (
    Rule("W101", "unused-sort", WARNING, "a sort that no declaration, law or object uses"),
    Rule("W102", "unused-static", WARNING, "a static that no law, default or goal mentions"),
    Rule("W103", "unused-fluent", WARNING, "a fluent that no law, default, goal or record mentions"),
    Rule("W104", "unused-action", WARNING, "an action that no law or happening mentions"),
    Rule("W105", "unused-object", WARNING, "an object that no static, fluent or action can take"),
    Rule("W106", "empty-sort", WARNING, "a sort in use that has no objects"),
    Rule("W107", "unchanging-basic-fluent", WARNING, "a basic fluent that no causal law changes"),
    Rule("W108", "defined-fluent-without-rule", WARNING, "a defined fluent that no state constraint defines"),
    Rule("W109", "action-without-effects", WARNING, "an agent action with no causal law"),
    Rule("W201", "conflicting-effects", WARNING, "two causal laws of one action that cause a literal and its complement"),
    Rule("W202", "singleton-variable", WARNING, "a variable that occurs only once in a law"),
    Rule("W301", "never-executable-action", WARNING, "an action that no state lets happen"),
    Rule("W302", "unsatisfiable-state-constraints", WARNING, "laws that no state satisfies"),
    Rule("W303", "fixed-basic-fluent", WARNING, "a basic fluent that the laws fix in every state"),
    Rule("W401", "inapplicable-default", WARNING, "a default that can never apply"),
    Rule("W402", "unobservable-exception", WARNING, "an exception that can never defeat its default"),
    Rule("W403", "unobservable-exogenous-action", WARNING, "an exogenous action that no observation could reveal"),
    Rule("W404", "unchangeable-goal", WARNING, "a goal on a fluent that no action can change"),
    Rule("W501", "no-plan", WARNING, "a scenario whose goal no plan of at most N steps reaches"),
    Rule("W502", "unexplainable-history", WARNING, "a scenario whose history no explanation makes consistent"),
    Rule("W503", "scenario-without-domain", WARNING, "a scenario file with no domain file beside it"),
)

for _rule in LINT_RULES:
    if CODES.get(_rule.code) != _rule:  # a reload (tests, the language server) registers once
        register(_rule)
