// Tokenizes .al files with syntaxes/al.tmLanguage.json as VS Code does
// (vscode-textmate on vscode-oniguruma) and checks what it gives:
//
// - every shipped .al under domains/ and the samples in test/sample/ tokenize to
//   the end of every line, and every character but blanks gets a scope of its
//   own (nothing is left as bare `source.al` or a section's `meta`), none of
//   them `invalid`;
// - chosen tokens get the scopes listed in EXPECTED below;
// - every keyword of grammar/al.lark, wherever it stands in those files
//   outside a comment, gets a keyword's scope, and stands somewhere.
//
// Run with `node test/tokenize.js` (npm test) from editors/vscode, after
// `npm ci`; tests/test_editors.py runs it. It prints a JSON summary on stdout
// and exits 1, naming each failure on stderr, if any check fails.
"use strict";

const fs = require("fs");
const path = require("path");
const vsctm = require("vscode-textmate");
const oniguruma = require("vscode-oniguruma");

const HERE = path.join(__dirname, "..");
const ROOT = path.join(HERE, "..", "..");
const GRAMMAR = path.join(HERE, "syntaxes", "al.tmLanguage.json");
const LARK = path.join(ROOT, "grammar", "al.lark");

// [file (from the repository's root), a piece of the line, the token, its scope]:
// the token is the first on the first line holding the piece, at or after it; a
// piece that starts with ^ starts its line, a token that ends with ... is the
// start of a longer one.
const EXPECTED = [
  ["domains/restaurant/restaurant.al", "move(R, L) causes", "causes", "keyword.control.al"],
  ["domains/restaurant/restaurant.al", "move(R, L) causes", "R", "variable.other.al"],
  ["domains/restaurant/restaurant.al", "move(R, L) causes", "move", "entity.name.function.al"],
  ["domains/restaurant/restaurant.al", "% The robot waiter", "%", "punctuation.definition.comment.al"],
  ["domains/restaurant/restaurant.al", "% The robot waiter", " The robot waiter...", "comment.line.percentage.al"],
  ["domains/restaurant/restaurant.al", "^sorts", "sorts", "keyword.other.section.al"],
  ["domains/restaurant/restaurant.al", "location, thing :: entity.", "::", "keyword.operator.subsort.al"],
  ["domains/restaurant/restaurant.al", "location, thing :: entity.", "entity", "entity.name.type.al"],
  ["domains/restaurant/restaurant.al", "wheel_count = 0..4.", "0", "constant.numeric.integer.al"],
  ["domains/restaurant/restaurant.al", "wheel_count = 0..4.", "..", "keyword.operator.range.al"],
  ["domains/restaurant/restaurant.al", "rob1 : robot.", "rob1", "entity.name.constant.al"],
  ["domains/restaurant/restaurant.al", "rob1 : robot.", "robot", "entity.name.type.al"],
  ["domains/restaurant/restaurant.al", "^fluents", "fluents", "keyword.other.section.al"],
  ["domains/restaurant/restaurant.al", "^laws", "laws", "keyword.other.section.al"],
  ["domains/restaurant/restaurant.al", "open(R, D) causes is_open(D) if", "if", "keyword.control.al"],
  ["domains/restaurant/restaurant.al", "impossible move(R, L)", "impossible", "keyword.control.al"],
  ["domains/restaurant/restaurant.al", "  -in_hand(R, O2) if", "!=", "keyword.operator.comparison.al"],
  ["domains/restaurant/restaurant.al", "classify: is_a", "classify", "entity.name.label.al"],
  ["domains/restaurant/restaurant.al", "classify: is_a", ":+", "keyword.operator.cr.al"],
  ["domains/restaurant/restaurant.al", "prefer dish_at_table", "prefer", "keyword.control.al"],
  ["domains/restaurant/restaurant.al", "dish_at_table: initially", "initially", "keyword.control.al"],
  ["domains/restaurant/locked_door.al", "-is_open(d2).", "-", "keyword.operator.negation.al"],
  ["domains/restaurant/locked_door.al", "-is_open(d2).", "d2", "constant.other.symbol.al"],
  ["domains/restaurant/locked_door.al", "-is_open(d2).", ".", "punctuation.terminator.statement.al"],
  ["domains/restaurant/locked_door.al", "^initially", "initially", "keyword.other.section.al"],
  ["domains/restaurant/locked_door.al", "^history", "history", "keyword.other.section.al"],
  ["domains/restaurant/locked_door.al", "hpd(move(rob1, a2), 0).", "hpd", "support.function.builtin.al"],
  ["domains/restaurant/locked_door.al", "hpd(move(rob1, a2), 0).", "0", "constant.numeric.integer.al"],
  ["domains/blocks/blocks.al", "%* Blocks world.", "%*", "punctuation.definition.comment.begin.al"],
  ["domains/blocks/blocks.al", "^   Blocks stand", "   Blocks stand...", "comment.block.percentage.al"],
  ["domains/blocks/blocks.al", "basic on(block, thing).", "basic", "storage.modifier.al"],
  ["domains/blocks/blocks.al", "basic on(block, thing).", "on", "entity.name.function.al"],
  ["domains/blocks/blocks.al", "basic on(block, thing).", "block", "entity.name.type.al"],
  ["domains/blocks/blocks.al", "agent put(block, thing).", "agent", "storage.modifier.al"],
  ["domains/textbook/choices.al", "false if -a, -b.", "false", "constant.language.boolean.al"],
  ["domains/textbook/tweety.al", "unless penguin(X)", "unless", "keyword.control.al"],
  ["domains/restaurant/return_dish.al", "^goal", "goal", "keyword.other.section.al"],
  ["editors/vscode/test/sample/domain.al", "depth = -2..2.", "-", "keyword.operator.arithmetic.al"],
  ["editors/vscode/test/sample/domain.al", "L < 1 + 0 * 2 - 1.", "<", "keyword.operator.comparison.al"],
  ["editors/vscode/test/sample/domain.al", "L < 1 + 0 * 2 - 1.", "*", "keyword.operator.arithmetic.al"],
  ["editors/vscode/test/sample/domain.al", "|L - 3| / 2 > L \\ 2.", "|", "keyword.operator.arithmetic.al"],
  ["editors/vscode/test/sample/domain.al", "|L - 3| / 2 > L \\ 2.", "/", "keyword.operator.arithmetic.al"],
  ["editors/vscode/test/sample/domain.al", "|L - 3| / 2 > L \\ 2.", "\\", "keyword.operator.arithmetic.al"],
  ["editors/vscode/test/sample/domain.al", "exogenous drop(box).", "exogenous", "storage.modifier.al"],
  ["editors/vscode/test/sample/domain.al", "defined covered(thing).", "defined", "storage.modifier.al"],
  ["editors/vscode/test/sample/domain.al", "basic aimed : box.", "aimed", "entity.name.function.al"],
  ["editors/vscode/test/sample/domain.al", "basic aimed : box.", "box", "entity.name.type.al"],
  ["editors/vscode/test/sample/domain.al", "basic stacked(box) : thing.", "thing", "entity.name.type.al"],
  ["editors/vscode/test/sample/domain.al", "^defaults", "defaults", "keyword.other.section.al"],
  ["editors/vscode/test/sample/domain.al", "prefer light over start.", "over", "keyword.control.al"],
  ["editors/vscode/test/sample/domain.al", "prefer light over start.", "start", "entity.name.label.al"],
  ["editors/vscode/test/sample/domain.al", "T = rob1.", "rob1", "constant.other.symbol.al"],
  ["editors/vscode/test/sample/scene.al", "obs(on(b1, rob1), true, 1).", "true", "constant.language.boolean.al"],
  ["editors/vscode/test/sample/scene.al", "obs(on(b1, rob1), true, 1).", "obs", "support.function.builtin.al"],
];

// Lines that are not AL, for the scopes of mistakes.
const MISTAKES = [
  ["laws\n  a :- b.", ":-", "invalid.illegal.neck.al"],
];

const KEYWORD_SCOPE = /^(keyword|storage|support|constant\.language)\./;

async function load() {
  const wasm = fs.readFileSync(require.resolve("vscode-oniguruma/release/onig.wasm")).buffer;
  await oniguruma.loadWASM(wasm);
  const registry = new vsctm.Registry({
    onigLib: Promise.resolve({
      createOnigScanner: (patterns) => new oniguruma.OnigScanner(patterns),
      createOnigString: (text) => new oniguruma.OnigString(text),
    }),
    loadGrammar: async (scopeName) => scopeName === "source.al"
      ? vsctm.parseRawGrammar(fs.readFileSync(GRAMMAR, "utf8"), GRAMMAR)
      : null,
  });
  return registry.loadGrammar("source.al");
}

// Every line's tokens: [{line, text, start, end, scopes}], and the lines cut short.
function tokenize(grammar, text) {
  const tokens = [], short = [];
  let stack = vsctm.INITIAL;
  text.split(/\r?\n/).forEach((line, number) => {
    const result = grammar.tokenizeLine(line, stack, 1000);
    if (result.stoppedEarly) short.push(number + 1);
    for (const t of result.tokens) {
      tokens.push({ line: number + 1, text: line.slice(t.startIndex, t.endIndex),
                    start: t.startIndex, end: t.endIndex, scopes: t.scopes });
    }
    stack = result.ruleStack;
  });
  return { tokens, short };
}

function alFiles(folder) {
  return fs.readdirSync(folder, { withFileTypes: true }).flatMap((entry) => {
    const full = path.join(folder, entry.name);
    if (entry.isDirectory()) return alFiles(full);
    return entry.name.endsWith(".al") ? [full] : [];
  }).sort();
}

function keywords() {
  const lark = fs.readFileSync(LARK, "utf8").replace(/^\s*\/\/.*$/gm, "");
  return [...new Set([...lark.matchAll(/"([a-z]+)"/g)].map((m) => m[1]))].sort();
}

function leaf(token) {
  return token.scopes[token.scopes.length - 1];
}

async function main() {
  const grammar = await load();
  const failures = [];
  const files = [...alFiles(path.join(ROOT, "domains")), ...alFiles(path.join(HERE, "test", "sample"))];
  const tokenized = new Map();
  let lines = 0, count = 0;
  for (const file of files) {
    const text = fs.readFileSync(file, "utf8");
    const name = path.relative(ROOT, file);
    const { tokens, short } = tokenize(grammar, text);
    tokenized.set(name, { text, tokens });
    lines += text.split(/\r?\n/).length;
    count += tokens.length;
    for (const number of short) failures.push(`${name}:${number}: tokenizing stopped before the end of the line`);
    for (const t of tokens) {
      const scope = leaf(t);
      const where = `${name}:${t.line}:${t.start + 1}`;
      if (t.text.trim() && (scope === "source.al" || scope.startsWith("meta."))) {
        failures.push(`${where}: \`${t.text}\` has no scope of its own (${t.scopes.join(" ")})`);
      }
      if (t.scopes.some((s) => s.startsWith("invalid."))) {
        failures.push(`${where}: \`${t.text}\` is marked invalid (${t.scopes.join(" ")})`);
      }
    }
  }

  for (const [name, piece, token, scope] of EXPECTED) {
    const found = tokenized.get(name);
    const starts = piece.startsWith("^");
    const text = starts ? piece.slice(1) : piece;
    const line = found ? found.text.split(/\r?\n/).findIndex((l) => starts ? l.startsWith(text) : l.includes(text)) : -1;
    if (line < 0) {
      failures.push(`${name}: no line holds \`${piece}\``);
      continue;
    }
    const column = found.text.split(/\r?\n/)[line].indexOf(text);
    const same = token.endsWith("...") ? (t) => t.text.startsWith(token.slice(0, -3)) : (t) => t.text === token;
    const hit = found.tokens.find((t) => t.line === line + 1 && t.start >= column && same(t));
    if (!hit) {
      failures.push(`${name}:${line + 1}: no token \`${token}\` at or after \`${piece}\``);
    } else if (!hit.scopes.includes(scope)) {
      failures.push(`${name}:${line + 1}:${hit.start + 1}: \`${token}\` is ${hit.scopes.join(" ")}, not ${scope}`);
    }
  }

  for (const [text, token, scope] of MISTAKES) {
    const hit = tokenize(grammar, text).tokens.find((t) => t.text === token);
    if (!hit || !hit.scopes.includes(scope)) {
      failures.push(`${JSON.stringify(text)}: \`${token}\` is ${hit ? hit.scopes.join(" ") : "no token"}, not ${scope}`);
    }
  }

  const words = keywords();
  for (const word of words) {
    const uses = [];
    for (const [name, { tokens }] of tokenized) {
      for (const t of tokens) {
        if (t.text === word && !t.scopes.some((s) => s.startsWith("comment."))) uses.push([name, t]);
      }
    }
    if (!uses.length) failures.push(`keyword \`${word}\` of grammar/al.lark stands in no tokenized file outside comments: add it to test/sample/`);
    for (const [name, t] of uses) {
      if (!KEYWORD_SCOPE.test(leaf(t))) {
        failures.push(`${name}:${t.line}:${t.start + 1}: keyword \`${word}\` is ${t.scopes.join(" ")}`);
      }
    }
  }

  console.log(JSON.stringify({ files: files.length, lines, tokens: count, expected: EXPECTED.length,
                               keywords: words, failures: failures.length }));
  for (const failure of failures) console.error(failure);
  process.exitCode = failures.length ? 1 : 0;
}

main().catch((error) => {
  console.error(error && error.stack || error);
  process.exitCode = 2;
});
