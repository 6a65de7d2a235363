#!/usr/bin/env node
/*
 * Batch runner for answer_check.js in node (used by the Python tests).
 *
 * Reads JSON from stdin: {"cases": [{"text": "...", "expected": {...export...}}, ...]}
 * and writes JSON to stdout: {"verdicts": [...], "forbidden_calls": n, "tables": {...}}.
 * eval and the Function constructor are replaced by traps before the checker is loaded, so a
 * call to either is counted (and fails) instead of running.
 */
"use strict";

var forbiddenCalls = 0;
function trap() {
  forbiddenCalls += 1;
  throw new Error("eval/Function must not be used");
}
var OriginalFunction = Function;
globalThis.eval = trap;
globalThis.Function = trap;
Object.defineProperty(OriginalFunction.prototype, "constructor", { value: trap });

var MFMAnswer = require("./answer_check.js");

var chunks = [];
process.stdin.on("data", function (chunk) { chunks.push(chunk); });
process.stdin.on("end", function () {
  var request = JSON.parse(Buffer.concat(chunks).toString("utf8"));
  var verdicts = (request.cases || []).map(function (c) { return MFMAnswer.check(c.text, c.expected); });
  var tables = {
    error_codes: MFMAnswer.ERROR_CODES,
    limits: MFMAnswer.DEFAULT_LIMITS,
    greek_letters: MFMAnswer.GREEK_LETTERS,
    python_keywords: MFMAnswer.PYTHON_KEYWORDS,
    function_aliases: MFMAnswer.FUNCTION_ALIASES,
    function_names: MFMAnswer.FUNCTION_NAMES
  };
  process.stdout.write(JSON.stringify({ verdicts: verdicts, forbidden_calls: forbiddenCalls, tables: tables }));
});
