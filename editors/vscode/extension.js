// The VS Code side of alc: starts `alc lsp` for .al files and restarts it when
// the alc settings change. Highlighting comes from syntaxes/al.tmLanguage.json,
// which VS Code reads itself.
"use strict";

const vscode = require("vscode");
const { LanguageClient } = require("vscode-languageclient/node");

let client;

async function start() {
  const settings = vscode.workspace.getConfiguration("alc");
  const command = settings.get("command") || "alc";
  const args = settings.get("args") || ["lsp"];
  client = new LanguageClient(
    "alc",
    "alc",
    { command, args },  // over stdio; alc writes only the protocol to stdout
    { documentSelector: [{ scheme: "file", language: "al-action" }] },
  );
  try {
    await client.start();
  } catch (error) {
    client = undefined;
    vscode.window.showErrorMessage(
      `alc: could not start \`${[command, ...args].join(" ")}\` (${error.message || error}). ` +
      "Set alc.command to the alc of your virtual environment, e.g. /path/to/alc/.venv/bin/alc.");
  }
}

async function stop() {
  if (client) {
    const running = client;
    client = undefined;
    await running.stop();
  }
}

exports.activate = async function (context) {
  context.subscriptions.push(
    vscode.commands.registerCommand("alc.restartServer", async () => {
      await stop();
      await start();
    }),
    vscode.workspace.onDidChangeConfiguration(async (event) => {
      if (event.affectsConfiguration("alc")) {
        await stop();
        await start();
      }
    }),
  );
  await start();
};

exports.deactivate = stop;
