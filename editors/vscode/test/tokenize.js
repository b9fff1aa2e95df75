// Tokenise .hier files with the extension's TextMate grammar (vscode-textmate with the Oniguruma
// regular expressions VS Code uses) and fail on any token whose scope the grammar does not
// define, any comment text outside a comment scope, any keyword left unscoped, and any unit after
// a number without the unit scope.
//
// usage: node tokenize.js GRAMMAR.json KEYWORD,KEYWORD,... FILE.hier...
// (vscode-textmate and vscode-oniguruma resolved through NODE_PATH; tests/editor_grammar.rs runs it)
"use strict";
const fs = require("fs");
const vsctm = require("vscode-textmate");
const oniguruma = require("vscode-oniguruma");

const [grammarPath, keywordList, ...files] = process.argv.slice(2);
const UNITS = new Set(["m", "cm", "mm", "deg", "rad", "s", "m/s", "cm/s", "mm/s"]);
const keywords = new Set(keywordList.split(",").filter(k => k && !UNITS.has(k)));
const grammarText = fs.readFileSync(grammarPath, "utf8");
const grammarJson = JSON.parse(grammarText);

// Every scope the grammar names.
const known = new Set([grammarJson.scopeName]);
(function collect(node) {
  if (Array.isArray(node)) return node.forEach(collect);
  if (node && typeof node === "object") {
    for (const [k, v] of Object.entries(node)) {
      if (k === "name" && typeof v === "string") known.add(v);
      else collect(v);
    }
  }
})(grammarJson.repository);
(grammarJson.patterns || []).forEach(p => p.name && known.add(p.name));

const wasm = fs.readFileSync(require.resolve("vscode-oniguruma/release/onig.wasm")).buffer;
const onigLib = oniguruma.loadWASM(wasm).then(() => ({
  createOnigScanner: patterns => new oniguruma.OnigScanner(patterns),
  createOnigString: s => new oniguruma.OnigString(s),
}));
const registry = new vsctm.Registry({
  onigLib,
  loadGrammar: async scope => (scope === grammarJson.scopeName ? vsctm.parseRawGrammar(grammarText, grammarPath) : null),
});

/// Where a line's comment starts (outside a string), or -1.
function commentStart(line) {
  let inString = false;
  for (let i = 0; i < line.length; i++) {
    if (line[i] === '"') inString = !inString;
    else if (!inString && line.startsWith("//", i)) return i;
  }
  return -1;
}

(async () => {
  const grammar = await registry.loadGrammar(grammarJson.scopeName);
  const failures = [];
  let tokens = 0, keywordTokens = 0, units = 0, comments = 0;
  for (const file of files) {
    const lines = fs.readFileSync(file, "utf8").split("\n");
    let stack = vsctm.INITIAL;
    lines.forEach((line, n) => {
      const r = grammar.tokenizeLine(line, stack);
      stack = r.ruleStack;
      const comment = commentStart(line);
      let previousNumber = false;
      for (const t of r.tokens) {
        tokens++;
        const text = line.substring(t.startIndex, t.endIndex);
        const where = `${file}:${n + 1}:${t.startIndex + 1} \`${text}\``;
        for (const s of t.scopes) if (!known.has(s)) failures.push(`${where}: unknown scope ${s}`);
        const inner = t.scopes.slice(1);
        const isComment = inner.some(s => s.startsWith("comment."));
        if (comment >= 0 && t.startIndex >= comment) {
          comments++;
          if (!isComment) failures.push(`${where}: comment text outside a comment scope (${inner.join(" ")})`);
          continue;
        }
        if (isComment) failures.push(`${where}: code in a comment scope`);
        const word = text.trim();
        if (word === "") continue;
        if (inner.some(s => s.startsWith("string."))) { previousNumber = false; continue; }
        if (UNITS.has(word) && previousNumber) {
          units++;
          if (!inner.includes("keyword.other.unit.seqasub")) failures.push(`${where}: a unit without the unit scope (${inner.join(" ")})`);
        } else if (keywords.has(word)) {
          keywordTokens++;
          if (inner.length === 0 || inner.every(s => s === "variable.other.seqasub"))
            failures.push(`${where}: a keyword without a keyword scope (${inner.join(" ") || "none"})`);
        }
        previousNumber = inner.includes("constant.numeric.seqasub");
      }
    });
  }
  console.log(`${files.length} files, ${tokens} tokens: ${keywordTokens} keywords, ${units} units, ${comments} comment tokens checked`);
  if (failures.length) {
    console.log(failures.slice(0, 50).join("\n"));
    if (failures.length > 50) console.log(`... and ${failures.length - 50} more`);
    process.exit(1);
  }
})().catch(e => { console.error(e); process.exit(2); });
