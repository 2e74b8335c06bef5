// Runs extension.js against stand-ins for the `vscode` module and for
// vscode-languageclient's LanguageClient, where VS Code itself cannot run: the
// client is started with alc.command and alc.args, restarted when they change,
// stopped on deactivate, and a failed start names the setting to change.
// Prints a JSON summary; exits 1 naming each failure on stderr.
"use strict";

const Module = require("module");
const assert = require("assert");

const events = [];
let settings = { command: "/venv/bin/alc", args: ["lsp"] };
let failStart = false;
let configurationListener;

class FakeClient {
  constructor(id, name, server, options) {
    Object.assign(this, { id, name, server, options });
    events.push(["new", server.command, server.args, options.documentSelector]);
  }
  async start() {
    events.push(["start"]);
    if (failStart) throw new Error("spawn ENOENT");
  }
  async stop() { events.push(["stop"]); }
}

const vscode = {
  workspace: {
    getConfiguration: (section) => ({ get: (key) => (section === "alc" ? settings[key] : undefined) }),
    onDidChangeConfiguration: (listener) => { configurationListener = listener; return { dispose() {} }; },
  },
  commands: { registerCommand: (name) => { events.push(["command", name]); return { dispose() {} }; } },
  window: { showErrorMessage: (text) => { events.push(["error", text]); } },
};

const load = Module._load;
Module._load = function (request, parent, isMain) {
  if (request === "vscode") return vscode;
  if (request === "vscode-languageclient/node") return { LanguageClient: FakeClient };
  return load.call(this, request, parent, isMain);
};

async function main() {
  const extension = require("../extension.js");
  const manifest = require("../package.json");
  const context = { subscriptions: [] };
  await extension.activate(context);
  assert.deepStrictEqual(events.shift(), ["command", "alc.restartServer"]);
  assert.deepStrictEqual(events.shift(),
    ["new", "/venv/bin/alc", ["lsp"], [{ scheme: "file", language: "al-action" }]]);
  assert.deepStrictEqual(events.shift(), ["start"]);
  assert.deepStrictEqual(manifest.contributes.commands.map((c) => c.command), ["alc.restartServer"]);

  settings = { command: "alc", args: ["lsp", "--verbose"] };
  await configurationListener({ affectsConfiguration: (section) => section === "alc" });
  assert.deepStrictEqual(events.splice(0), [["stop"], ["new", "alc", ["lsp", "--verbose"],
    [{ scheme: "file", language: "al-action" }]], ["start"]]);
  await configurationListener({ affectsConfiguration: () => false });
  assert.deepStrictEqual(events.splice(0), []);

  failStart = true;
  await configurationListener({ affectsConfiguration: () => true });
  const [stop, created, started, error] = events.splice(0);
  assert.deepStrictEqual([stop, created[0], started], [["stop"], "new", ["start"]]);
  assert.strictEqual(error[0], "error");
  assert.match(error[1], /alc\.command/);
  await extension.deactivate();  // nothing running: no stop
  assert.deepStrictEqual(events.splice(0), []);

  failStart = false;
  await configurationListener({ affectsConfiguration: () => true });
  events.splice(0);
  await extension.deactivate();
  assert.deepStrictEqual(events.splice(0), [["stop"]]);
  console.log(JSON.stringify({ activated: true, subscriptions: context.subscriptions.length }));
}

main().catch((error) => {
  console.error(error && error.stack || error);
  process.exitCode = 1;
});
