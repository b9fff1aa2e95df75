// The seqasub extension: highlighting comes from the grammar in package.json; this starts the
// language server, `seqasub lsp` (the binary named by the `seqasub.path` setting), for .hier files.
"use strict";
const vscode = require("vscode");
const { LanguageClient } = require("vscode-languageclient/node");

let client;

function activate(context) {
  const command = vscode.workspace.getConfiguration("seqasub").get("path") || "seqasub";
  const server = { command, args: ["lsp"] };
  client = new LanguageClient(
    "seqasub",
    "seqasub language server",
    { run: server, debug: server },
    { documentSelector: [{ scheme: "file", language: "seqasub" }, { scheme: "untitled", language: "seqasub" }] }
  );
  context.subscriptions.push({ dispose: () => client && client.stop() });
  return client.start();
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
