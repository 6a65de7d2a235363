/*
 * answer_check.js: check a typed answer in the browser against expected values exported by
 * mfm_sym.exercises.equivalence.export_for_browser, without ever seeing the expected formula.
 *
 * The same grammar, limits, error codes and comparison rules as the Python side
 * (mfm_sym/exercises/safe_parse.py and equivalence.py): a tokenizer and a Pratt parser build an
 * AST that is evaluated numerically at the exported points.  No eval, no Function constructor,
 * no timers with strings: the answer is data, never code.
 *
 * Load it with <script src="answer_check.js"></script> (it defines window.MFMAnswer) or
 * require() it in node (module.exports).  The API:
 *
 *   MFMAnswer.check(studentText, expected) -> {status, message, kind, entries, hints, factor,
 *                                              code, position, method}
 *     status: "correct" | "incorrect" | "undecided" | "invalid";
 *     entries: [{row, col, kind, message, factor}] with 1-based row and col;
 *     code/position: the error code and 0-based character position of an invalid answer.
 *   MFMAnswer.parse(text, vocabulary) -> AST (throws MFMAnswer.AnswerError)
 *
 * Differences from Python, by design: numbers are IEEE doubles (Python reads literals exactly,
 * so e.g. 1/(0.1*3-0.3) is a division by zero there and a large number here), and there is no
 * exact fallback, so an answer that is close but not within rtol, or one checked at fewer
 * points than min_points, is "undecided".
 */
(function (root, factory) {
  "use strict";
  var api = factory();
  if (typeof module === "object" && module && module.exports) {
    module.exports = api;
  } else {
    root.MFMAnswer = api;
  }
})(typeof globalThis !== "undefined" ? globalThis : typeof self !== "undefined" ? self : this, function () {
  "use strict";

  var EXPORT_FORMAT = "mfm-answer/1";

  var ERROR_CODES = [
    "empty", "too_long", "too_many_tokens", "too_deep", "too_large", "bad_character", "not_allowed",
    "syntax", "missing_operator", "ambiguous", "unknown_name", "unknown_function", "not_a_function",
    "needs_parentheses", "wrong_arity", "power_tower", "exponent_too_large", "number_too_large",
    "out_of_range", "undefined", "shape"
  ];

  var DEFAULT_LIMITS = {
    max_length: 2000, max_tokens: 1000, max_depth: 50, max_exponent: 100.0, max_digits: 40,
    max_literal_exponent: 300, max_magnitude: 1e300, max_size: 20000, max_matrix_dim: 20
  };

  var GREEK_LETTERS = {
    "\u03b1": "alpha", "\u03b2": "beta", "\u03b3": "gamma", "\u03b4": "delta", "\u03b5": "epsilon",
    "\u03f5": "epsilon", "\u03b6": "zeta", "\u03b7": "eta", "\u03b8": "theta", "\u03d1": "theta",
    "\u03b9": "iota", "\u03ba": "kappa", "\u03bb": "lambda", "\u03bc": "mu", "\u00b5": "mu",
    "\u03bd": "nu", "\u03be": "xi", "\u03c0": "pi", "\u03c1": "rho", "\u03f1": "rho",
    "\u03c3": "sigma", "\u03c2": "sigma", "\u03c4": "tau", "\u03c5": "upsilon", "\u03c6": "phi",
    "\u03d5": "phi", "\u03c7": "chi", "\u03c8": "psi", "\u03c9": "omega",
    "\u0393": "Gamma", "\u0394": "Delta", "\u0398": "Theta", "\u039b": "Lambda", "\u039e": "Xi",
    "\u03a0": "Pi", "\u03a3": "Sigma", "\u03a6": "Phi", "\u03a8": "Psi", "\u03a9": "Omega"
  };

  var PYTHON_KEYWORDS = (
    "False None True and as assert async await break class continue def del elif else except " +
    "finally for from global if import in is lambda nonlocal not or pass raise return try while " +
    "with yield").split(" ");

  var FUNCTION_ALIASES = { ln: "log", arcsin: "asin", arccos: "acos", arctan: "atan" };

  function Undefined() {}

  function reciprocalOf(fn) {
    return function (x) {
      var v = fn(x);
      if (v === 0) { throw new Undefined(); }
      return 1 / v;
    };
  }

  function domain(fn, ok) {
    return function (x) {
      if (!ok(x)) { throw new Undefined(); }
      return fn(x);
    };
  }

  // [arity, value at constant arguments (with the domain checks of the Python side), value at points]
  var FUNCTIONS = {
    sin: [1, Math.sin, Math.sin],
    cos: [1, Math.cos, Math.cos],
    tan: [1, Math.tan, Math.tan],
    cot: [1, reciprocalOf(Math.tan), function (x) { return 1 / Math.tan(x); }],
    sec: [1, reciprocalOf(Math.cos), function (x) { return 1 / Math.cos(x); }],
    csc: [1, reciprocalOf(Math.sin), function (x) { return 1 / Math.sin(x); }],
    asin: [1, domain(Math.asin, function (x) { return x >= -1 && x <= 1; }), Math.asin],
    acos: [1, domain(Math.acos, function (x) { return x >= -1 && x <= 1; }), Math.acos],
    atan: [1, Math.atan, Math.atan],
    atan2: [2, function (y, x) { if (x === 0 && y === 0) { throw new Undefined(); } return Math.atan2(y, x); }, Math.atan2],
    sinh: [1, Math.sinh, Math.sinh],
    cosh: [1, Math.cosh, Math.cosh],
    tanh: [1, Math.tanh, Math.tanh],
    exp: [1, Math.exp, Math.exp],
    log: [1, domain(Math.log, function (x) { return x > 0; }), Math.log],
    sqrt: [1, domain(Math.sqrt, function (x) { return x >= 0; }), Math.sqrt],
    abs: [1, Math.abs, Math.abs]
  };

  var OPERATORS = { "+": "+", "-": "-", "*": "*", "/": "/", "^": "^", "\u2212": "-", "\u2013": "-", "\u00b7": "*", "\u22c5": "*" };
  var SUPERSCRIPTS = { "\u00b9": "1", "\u00b2": "2", "\u00b3": "3" };
  var COMBINING = { "\u0307": "_dot", "\u0308": "_ddot" };
  var DOTTED_LETTERS = { "\u1e8b": "x_dot", "\u1e8d": "x_ddot", "\u1e8f": "y_dot", "\u017c": "z_dot", "\u1e59": "r_dot" };
  var QUOTES = "'\"`\u2018\u2019\u201c\u201d";
  var WHITESPACE = " \t\n\r\u00a0";
  var PUNCTUATION = "()[],{}";
  var TRANSPOSE = "\u1d40";
  var LATEX_SPACES = ",;!: ";
  var LATEX_SIZES = ["left", "right", "big", "Big", "bigg", "Bigg"];
  var LATEX_OPERATORS = { "\\cdot": "*", "\\times": "*" };
  var LATEX_WRAPPERS = [["$$", "$$"], ["\\[", "\\]"], ["\\(", "\\)"], ["$", "$"]];
  var BRACKETS = { "(": ")", "[": "]", "{": "}" };
  var GREEK_OF_NAME = {};
  Object.keys(GREEK_LETTERS).reverse().forEach(function (letter) { GREEK_OF_NAME[GREEK_LETTERS[letter]] = letter; });
  var STAGES = {
    parse: "reading the answer",
    shape: "comparing shapes",
    numeric: "numeric comparison at {n} sample points"
  };
  var CHARACTER_HINTS = {
    "=": "an answer is an expression: leave out '=' and what stands before it",
    "\u00d7": "use * to multiply",
    "\u00f7": "use / to divide",
    "!": "factorials are not supported",
    "\\": "a backslash may only start a name such as \\theta"
  };
  var MAX_SUGGESTED_LENGTH = 40;
  var ROUNDED = 2e-2; // an entry this close (relative) at every point is called rounded, not wrong
  var BINDING = { "+": 10, "-": 10, "*": 20, "/": 20, "^": 40 };
  var UNARY_BINDING = 30;
  var MUL_BINDING = 20;

  function has(object, key) { return Object.prototype.hasOwnProperty.call(object, key); }
  function isDigit(c) { return c >= "0" && c <= "9"; }
  function isAsciiLetter(c) { return (c >= "a" && c <= "z") || (c >= "A" && c <= "Z"); }
  function isNameStart(c) { return isAsciiLetter(c) || c === "_"; }
  function isNameChar(c) { return isAsciiLetter(c) || isDigit(c) || c === "_"; }
  function isSubscript(c) { return c.length === 1 && c >= "\u2080" && c <= "\u2089"; }
  function subscriptDigit(c) { return String(c.charCodeAt(0) - 0x2080); }

  function AnswerError(code, message, position) {
    this.name = "AnswerError";
    this.code = code;
    this.message = message;
    this.position = position === undefined ? null : position;
  }
  AnswerError.prototype = Object.create(Error.prototype);
  AnswerError.prototype.constructor = AnswerError;
  AnswerError.prototype.toString = function () {
    return this.position === null ? this.message : this.message + " at character " + (this.position + 1);
  };

  function codePointLabel(ch) {
    var hex = ch.codePointAt(0).toString(16).toUpperCase();
    while (hex.length < 4) { hex = "0" + hex; }
    return "U+" + hex;
  }

  function characterError(ch, pos) {
    if (has(CHARACTER_HINTS, ch)) {
      return new AnswerError("bad_character", "character '" + ch + "' is not allowed: " + CHARACTER_HINTS[ch], pos);
    }
    var printable = /^[^\p{C}\p{Z}]$/u.test(ch);
    if (printable) {
      return new AnswerError("bad_character", "character '" + ch + "' (" + codePointLabel(ch) + ") is not allowed", pos);
    }
    return new AnswerError("bad_character", "invisible or control character " + codePointLabel(ch) + " is not allowed", pos);
  }

  // ---------------------------------------------------------------------------------------------
  // Tokenizer (positions count code points, as Python's str does)
  // ---------------------------------------------------------------------------------------------

  function tokenize(text, limits) {
    if (text.length > 2 * limits.max_length) {
      throw new AnswerError("too_long", "the answer is too long (more than " + limits.max_length + " characters)", limits.max_length);
    }
    var cs = unwrapLatex(Array.from(text));
    var n = cs.length;
    if (n > limits.max_length) {
      throw new AnswerError("too_long", "the answer is too long (" + n + " characters, at most " + limits.max_length + ")", limits.max_length);
    }
    var tokens = [];
    function push(kind, tokenText, pos, raw) {
      if (tokens.length >= limits.max_tokens) {
        throw new AnswerError("too_many_tokens", "the answer has too many parts (at most " + limits.max_tokens + ")", pos);
      }
      tokens.push({ kind: kind, text: tokenText, pos: pos, raw: raw, spaced: pos > 0 && WHITESPACE.indexOf(cs[pos - 1]) >= 0 });
    }
    var i = 0;
    while (i < n) {
      var ch = cs[i];
      var nxt = i + 1 < n ? cs[i + 1] : "";
      if (WHITESPACE.indexOf(ch) >= 0) {
        i += 1;
      } else if (ch === "\\" && nxt && LATEX_SPACES.indexOf(nxt) >= 0) {
        i += 2;
      } else if (ch === "\\" && (nxt === "{" || nxt === "}")) {  // LaTeX's \{ a, b \} is the book's column
        push(nxt, nxt, i, ch + nxt);
        i += 2;
      } else if (ch === "\\" && latexSizeAt(cs, i)) {
        i += 1 + latexSizeAt(cs, i);
      } else if (ch === TRANSPOSE) {
        push("T", "T", i, ch);
        i += 1;
      } else if (isDigit(ch) || (ch === "." && isDigit(nxt))) {
        var j = scanNumber(cs, i, limits);
        var literal = cs.slice(i, j).join("");
        push("num", literal, i, literal);
        i = j;
      } else if (isNameStart(ch) || has(GREEK_LETTERS, ch) || has(DOTTED_LETTERS, ch) || (ch === "\\" && isAsciiLetter(nxt))) {
        var scanned = scanName(cs, i);
        var raw = cs.slice(i, scanned[0]).join("");
        if (has(LATEX_OPERATORS, raw)) {
          push("op", LATEX_OPERATORS[raw], i, raw);
        } else {
          if (scanned[1].indexOf("__") >= 0) {
            throw new AnswerError("not_allowed", "names containing '__' are not allowed ('" + raw + "')", i);
          }
          push("name", scanned[1], i, raw);
        }
        i = scanned[0];
      } else if (ch === "*" && nxt === "*") {
        push("op", "^", i, "**");
        i += 2;
      } else if (has(OPERATORS, ch)) {
        push("op", OPERATORS[ch], i, ch);
        i += 1;
      } else if (PUNCTUATION.indexOf(ch) >= 0) {
        push(ch, ch, i, ch);
        i += 1;
      } else if (has(SUPERSCRIPTS, ch)) {
        push("op", "^", i, ch);
        push("num", SUPERSCRIPTS[ch], i, ch);
        i += 1;
      } else if (ch === ".") {
        throw new AnswerError("not_allowed", "'.' is allowed only inside a number such as 0.5 (there is no attribute access)", i);
      } else if (QUOTES.indexOf(ch) >= 0) {
        var last = tokens.length ? tokens[tokens.length - 1] : null;
        if ((ch === "'" || ch === "\u2019") && last && last.kind === "name" && last.pos + Array.from(last.raw).length === i) {
          throw new AnswerError("not_allowed", "primes are not supported: write a rate as a name such as " + last.raw + "_dot", i);
        }
        throw new AnswerError("not_allowed", "quotes are not allowed: an answer contains no strings", i);
      } else if (has(COMBINING, ch) || isSubscript(ch)) {
        throw new AnswerError("bad_character", "character " + codePointLabel(ch) + " may only follow a letter of a name", i);
      } else {
        throw characterError(ch, i);
      }
    }
    tokens.push({ kind: "end", text: "", pos: n, raw: "", spaced: false });
    return tokens;
  }

  function scanNumber(cs, i, limits) {
    var n = cs.length;
    var j = i;
    while (j < n && isDigit(cs[j])) { j += 1; }
    var digits = j - i;
    if (j < n && cs[j] === ".") {
      if (j + 1 < n && isDigit(cs[j + 1])) {
        j += 1;
        while (j < n && isDigit(cs[j])) { j += 1; digits += 1; }
      } else {
        throw new AnswerError("syntax", "a decimal point must be followed by digits", j);
      }
    }
    if (digits > limits.max_digits) {
      throw new AnswerError("number_too_large", "a number may have at most " + limits.max_digits + " digits", i);
    }
    if (j < n && (cs[j] === "e" || cs[j] === "E")) {
      var k = j + 1;
      if (k < n && (cs[k] === "+" || cs[k] === "-")) { k += 1; }
      if (k < n && isDigit(cs[k])) {
        var start = k;
        while (k < n && isDigit(cs[k])) { k += 1; }
        var exponentDigits = cs.slice(start, k).join("").replace(/^0+/, "");
        if (exponentDigits.length > 6 || parseInt(exponentDigits || "0", 10) > limits.max_literal_exponent) {
          throw new AnswerError("number_too_large", "the power of ten in a number may be at most " + limits.max_literal_exponent, i);
        }
        j = k;
      }
    }
    return j;
  }

  function startsWithAt(cs, word, i) {
    var w = Array.from(word);
    if (i + w.length > cs.length) { return false; }
    for (var k = 0; k < w.length; k++) { if (cs[i + k] !== w[k]) { return false; } }
    return true;
  }

  // LaTeX delimiters around the whole answer become spaces (positions stay those of the typed text)
  function unwrapLatex(cs) {
    var start = 0;
    var end = cs.length;
    while (start < end && /\s/.test(cs[start])) { start += 1; }
    while (end > start && /\s/.test(cs[end - 1])) { end -= 1; }
    for (var w = 0; w < LATEX_WRAPPERS.length; w++) {
      var opening = Array.from(LATEX_WRAPPERS[w][0]);
      var closing = Array.from(LATEX_WRAPPERS[w][1]);
      if (end - start >= opening.length + closing.length && startsWithAt(cs, LATEX_WRAPPERS[w][0], start) &&
          startsWithAt(cs, LATEX_WRAPPERS[w][1], end - closing.length)) {
        var out = cs.slice();
        var k;
        for (k = 0; k < opening.length; k++) { out[start + k] = " "; }
        for (k = 0; k < closing.length; k++) { out[end - closing.length + k] = " "; }
        return out;
      }
    }
    return cs;
  }

  function latexSizeAt(cs, i) {
    for (var w = 0; w < LATEX_SIZES.length; w++) {
      var word = LATEX_SIZES[w];
      var end = i + 1 + word.length;
      if (startsWithAt(cs, word, i + 1) && end < cs.length && ("()[]|.".indexOf(cs[end]) >= 0 || startsWithAt(cs, "\\{", end) || startsWithAt(cs, "\\}", end))) {
        return word.length;
      }
    }
    return 0;
  }

  function latexAccent(cs, i) {
    var accents = [["ddot", "_ddot"], ["dot", "_dot"]];
    for (var a = 0; a < accents.length; a++) {
      var k = i + 1 + accents[a][0].length;
      if (!startsWithAt(cs, accents[a][0], i + 1) || k >= cs.length) { continue; }
      var braced = cs[k] === "{";
      var start = braced ? k + 1 : k;
      if (start >= cs.length || !(isNameStart(cs[start]) || has(GREEK_LETTERS, cs[start]) || cs[start] === "\\")) { return null; }
      var scanned = scanName(cs, start, false);
      var end = scanned[0];
      if (braced) {
        if (end >= cs.length || cs[end] !== "}") { return null; }
        end += 1;
      }
      return [end, scanned[1] + accents[a][1]];
    }
    return null;
  }

  function braceSubscript(cs, j) {
    if (!(cs[j] === "_" && cs[j + 1] === "{")) { return 0; }
    var k = j + 2;
    while (k < cs.length && isNameChar(cs[k]) && cs[k] !== "_") { k += 1; }
    return k > j + 2 && k < cs.length && cs[k] === "}" ? k + 1 : 0;
  }

  // ^(1)_ or ^{(1)}_ after a name (the book's frame label): [index of the "_", digits], else null
  function frameLabel(cs, j) {
    var forms = [["^(", ")_"], ["^{(", ")}_"]];
    for (var f = 0; f < forms.length; f++) {
      if (!startsWithAt(cs, forms[f][0], j)) { continue; }
      var k = j + forms[f][0].length;
      var start = k;
      while (k < cs.length && isDigit(cs[k])) { k += 1; }
      if (k > start && startsWithAt(cs, forms[f][1], k)) { return [k + forms[f][1].length - 1, cs.slice(start, k).join("")]; }
    }
    return null;
  }

  function scanName(cs, i, accents) {
    var n = cs.length;
    var parts = [];
    var j = cs[i] === "\\" ? i + 1 : i;
    var accent = accents !== false && cs[i] === "\\" ? latexAccent(cs, i) : null;
    if (accent !== null) {
      j = accent[0];
      parts.push(accent[1]);
    }
    var previousWasSubscript = false;
    while (j < n) {
      var c = cs[j];
      var subscript = false;
      var braceEnd = braceSubscript(cs, j);
      if (braceEnd) {
        parts.push("_" + cs.slice(j + 2, braceEnd - 1).join(""));
        j = braceEnd;
        previousWasSubscript = false;
        continue;
      }
      var label = c === "^" ? frameLabel(cs, j) : null;
      if (label !== null) {
        j = label[0];
        parts.push(label[1]);
        previousWasSubscript = false;
        continue;
      }
      if (isNameChar(c)) {
        parts.push(c);
      } else if (has(GREEK_LETTERS, c)) {
        parts.push(GREEK_LETTERS[c]);
      } else if (has(DOTTED_LETTERS, c)) {
        parts.push(DOTTED_LETTERS[c]);
      } else if (has(COMBINING, c)) {
        parts.push(COMBINING[c]);
      } else if (isSubscript(c)) {
        parts.push(previousWasSubscript ? subscriptDigit(c) : "_" + subscriptDigit(c));
        subscript = true;
      } else {
        break;
      }
      previousWasSubscript = subscript;
      j += 1;
    }
    return [j, parts.join("")];
  }

  // ---------------------------------------------------------------------------------------------
  // Suggestions for unknown names
  // ---------------------------------------------------------------------------------------------

  function editDistance(a, b) {
    var previous = [];
    var i, j;
    for (j = 0; j <= b.length; j++) { previous.push(j); }
    for (i = 1; i <= a.length; i++) {
      var current = [i];
      for (j = 1; j <= b.length; j++) {
        current.push(Math.min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (a[i - 1] === b[j - 1] ? 0 : 1)));
      }
      previous = current;
    }
    return previous[b.length];
  }

  function byCodePoint(a, b) { return a < b ? -1 : a > b ? 1 : 0; }

  function splitIntoNames(name, names, partsLeft) {
    if (names.indexOf(name) >= 0) { return [name]; }
    if (partsLeft <= 1) { return null; }
    var candidates = names.filter(function (c) { return name.indexOf(c) === 0 && c !== name; });
    candidates.sort(function (a, b) { return b.length - a.length || byCodePoint(a, b); });
    for (var k = 0; k < candidates.length; k++) {
      var rest = splitIntoNames(name.slice(candidates[k].length), names, partsLeft - 1);
      if (rest) { return [candidates[k]].concat(rest); }
    }
    return null;
  }

  // (head, subscript digits, "" | "_dot" | "_ddot") of theta1_dot, theta_dot_1, J_2, ...; null otherwise
  function nameParts(name) {
    var match = /^([A-Za-z]+?)(?:_?([0-9]+))?(_dot|_ddot)?(?:_([0-9]+))?$/.exec(name);
    if (!match || (match[2] && match[4])) { return null; }
    return [match[1], match[2] || match[4] || "", match[3] || ""];
  }

  function displayName(name) {
    var parts = nameParts(name);
    if (parts === null) { return name; }
    var text = (has(GREEK_OF_NAME, parts[0]) ? GREEK_OF_NAME[parts[0]] : parts[0]) +
      (parts[2] === "_dot" ? "\u0307" : parts[2] === "_ddot" ? "\u0308" : "");
    return text + parts[1].split("").map(function (d) { return String.fromCharCode(0x2080 + Number(d)); }).join("");
  }

  function equivalentNames(name) {
    var parts = nameParts(name);
    var out = [name];
    if (parts !== null && parts[1]) {
      out.push(parts[0] + parts[1] + parts[2], parts[0] + "_" + parts[1] + parts[2]);
      if (parts[2]) { out.push(parts[0] + parts[2] + "_" + parts[1]); }
    }
    return out.filter(function (v, k) { return out.indexOf(v) === k; });
  }

  function rateSuggestion(name, vocabulary) {
    var prefixes = [["dd", "_ddot"], ["d", "_dot"]];
    for (var p = 0; p < prefixes.length; p++) {
      var prefix = prefixes[p][0];
      if (name.indexOf(prefix) !== 0 || name.length === prefix.length || nameParts(name.slice(prefix.length)) === null) { continue; }
      var candidates = equivalentNames(name.slice(prefix.length) + prefixes[p][1]);
      for (var k = 0; k < candidates.length; k++) {
        if (has(vocabulary.aliases, candidates[k])) {
          var real = vocabulary.names[vocabulary.aliases[candidates[k]]];
          return " (a rate has its own name: write it as " + real + " or " + displayName(real) + ")";
        }
      }
    }
    return "";
  }

  function suggestion(name, vocabulary) {
    if (name.length > MAX_SUGGESTED_LENGTH) { return ""; }
    var rate = rateSuggestion(name, vocabulary);
    if (rate) { return rate; }
    var valueNames = Object.keys(vocabulary.aliases).concat(Object.keys(vocabulary.constants)).sort(byCodePoint);
    var split = splitIntoNames(name, valueNames, 3);
    if (split && split.length > 1) { return " (did you mean " + split.join("*") + "?)"; }
    var candidates = valueNames.concat(vocabulary.functions).sort(byCodePoint);
    var best = null;
    for (var k = 0; k < candidates.length; k++) {
      var d = editDistance(name, candidates[k]);
      if (d <= 2 && d < name.length && (best === null || d < best[0])) { best = [d, candidates[k]]; }
    }
    if (best) { return " (did you mean '" + best[1] + "'?)"; }
    return name === "e" || name === "E" ? " (Euler's number is written exp(1))" : "";
  }

  // ---------------------------------------------------------------------------------------------
  // Parser: AST nodes carry shape (null for a scalar), size, isConst, approx and hasPow, with the
  // same rules as the Python parser
  // ---------------------------------------------------------------------------------------------

  function shapeText(shape) {
    return shape === null ? "a scalar" : "a " + shape[0] + "\u00d7" + shape[1] + " matrix";
  }

  function Parser(text, vocabulary) {
    this.vocabulary = vocabulary;
    this.limits = vocabulary.limits;
    this.tokens = tokenize(text, this.limits);
    this.index = 0;
  }

  Parser.prototype.peek = function () { return this.tokens[this.index]; };
  Parser.prototype.previous = function () { return this.tokens[this.index - 1]; };
  Parser.prototype.advance = function () {
    var token = this.tokens[this.index];
    if (token.kind !== "end") { this.index += 1; }
    return token;
  };
  Parser.prototype.unexpected = function (token) {
    if (token.kind === "end") { return new AnswerError("syntax", "the answer ends too early", token.pos); }
    return new AnswerError("syntax", "unexpected '" + token.raw + "'", token.pos);
  };

  Parser.prototype.parse = function () {
    if (this.peek().kind === "end") { throw new AnswerError("empty", "the answer is empty", 0); }
    var node = this.expression(0, 0);
    var token = this.peek();
    if (token.kind !== "end") {
      if (token.kind === ")" || token.kind === "]" || token.kind === "}") {
        throw new AnswerError("syntax", "unmatched '" + token.raw + "'", token.pos);
      }
      throw this.unexpected(token);
    }
    return node;
  };

  // ^T and ^{T} after a matrix, or when T is not a name of the exercise: a transpose (tokens used)
  Parser.prototype.transposeFollows = function (left) {
    var t = this.tokens;
    var k = this.index;
    var n;
    if (t[k + 1].kind === "name" && t[k + 1].raw === "T" && t[k + 2].kind !== "(") { n = 2; }
    else if (t[k + 1].kind === "{" && t[k + 2].raw === "T" && t[k + 3].kind === "}") { n = 4; }
    else { return 0; }
    return left.shape !== null || !has(this.vocabulary.aliases, "T") ? n : 0;
  };

  Parser.prototype.expression = function (minBinding, depth) {
    if (depth > this.limits.max_depth) {
      throw new AnswerError("too_deep", "the answer is nested too deeply (at most " + this.limits.max_depth + " levels)", this.peek().pos);
    }
    var left = this.prefix(depth);
    var lastOperator = null;
    for (;;) {
      var token = this.peek();
      var previousKind = this.previous().kind;
      if (token.kind === "T" || (token.kind === "op" && token.text === "^" && this.transposeFollows(left))) {
        if (BINDING["^"] <= minBinding) { break; }
        var used = token.kind === "T" ? 1 : this.transposeFollows(left);
        for (var u = 0; u < used; u++) { this.advance(); }
        left = this.transpose(left);
      } else if (token.kind === "op") {
        var binding = BINDING[token.text];
        if (binding <= minBinding) { break; }
        this.advance();
        var right = this.expression(token.text === "^" ? binding - 1 : binding, depth + 1);
        left = this.apply(token.text, left, right, token.pos);
        lastOperator = token.text;
      } else if ((token.kind === "name" || token.kind === "(" || token.kind === "[" || token.kind === "{") &&
                 (previousKind === "num" || previousKind === "name" || previousKind === ")" || previousKind === "}" || previousKind === "T")) {
        if (MUL_BINDING <= minBinding) { break; }
        if (lastOperator === "/" || lastOperator === "^") {
          throw new AnswerError("ambiguous", "ambiguous implicit multiplication after '" + lastOperator + "': add parentheses and '*'", token.pos);
        }
        var factor = this.expression(MUL_BINDING, depth + 1);
        left = this.apply("*", left, factor, token.pos);
        lastOperator = "*";
      } else if (token.kind === "num" || token.kind === "name" || token.kind === "(" || token.kind === "[" || token.kind === "{") {
        throw new AnswerError("missing_operator", "missing operator between '" + this.previous().raw + "' and '" + token.raw + "'", token.pos);
      } else {
        break;
      }
    }
    return left;
  };

  Parser.prototype.prefix = function (depth) {
    var token = this.advance();
    if (token.kind === "num") { return this.number(token); }
    if (token.kind === "name") {
      var following = this.peek();
      if (token.text === "frac" && token.raw === "\\frac" && following.kind === "{") { return this.fraction(token, depth); }
      if (following.kind === "(" && (!following.spaced || this.resolveFunction(token.text))) { return this.call(token, depth); }
      if (following.kind === "{" && this.resolveFunction(token.text)) { return this.call(token, depth); }
      return this.name(token);
    }
    if (token.kind === "(") {
      var inner = this.expression(0, depth + 1);
      this.expectClosing(")", token);
      return inner;
    }
    if (token.kind === "{") { return this.braces(token, depth); }
    if (token.kind === "[") { return this.matrix(token, depth); }
    if (token.kind === "op" && (token.text === "+" || token.text === "-")) {
      var operand = this.expression(UNARY_BINDING, depth + 1);
      return token.text === "+" ? operand : this.negate(operand, token.pos);
    }
    throw this.unexpected(token);
  };

  Parser.prototype.expectClosing = function (closing, opening) {
    var token = this.peek();
    if (token.kind === closing) { this.advance(); return; }
    if (token.kind === "end") { throw new AnswerError("syntax", "'" + opening.raw + "' is never closed", opening.pos); }
    throw this.unexpected(token);
  };

  function leaf(t, value, isConst) {
    return { t: t, value: value, shape: null, size: 1, isConst: isConst, approx: isConst ? value : null, hasPow: false, symbols: [] };
  }

  function unionSymbols(nodes) {
    var seen = {};
    var out = [];
    nodes.forEach(function (node) {
      node.symbols.forEach(function (s) { if (!has(seen, s)) { seen[s] = true; out.push(s); } });
    });
    return out;
  }

  Parser.prototype.number = function (token) {
    var approx = parseFloat(token.text);
    if (Math.abs(approx) > this.limits.max_magnitude) {
      throw new AnswerError("out_of_range", "the number is too large", token.pos);
    }
    return leaf("num", approx, true);
  };

  Parser.prototype.resolveFunction = function (name) {
    var primary = has(FUNCTION_ALIASES, name) ? FUNCTION_ALIASES[name] : name;
    return this.vocabulary.functions.indexOf(primary) >= 0 ? primary : null;
  };

  Parser.prototype.name = function (token) {
    var vocabulary = this.vocabulary;
    var name = token.text;
    if (has(vocabulary.aliases, name)) {
      var node = leaf("sym", vocabulary.aliases[name], false);
      node.symbols = [vocabulary.aliases[name]];
      return node;
    }
    if (has(vocabulary.constants, name)) { return leaf("num", vocabulary.constants[name], true); }
    if (this.resolveFunction(name)) {
      throw new AnswerError("needs_parentheses", "the function '" + token.raw + "' needs parentheses: " + name + "(...)", token.pos);
    }
    if (PYTHON_KEYWORDS.indexOf(token.raw) >= 0) {
      throw new AnswerError("not_allowed", "'" + token.raw + "' is a Python keyword and has no meaning in an answer", token.pos);
    }
    throw new AnswerError("unknown_name", "unknown name '" + token.raw + "'" + suggestion(name, vocabulary), token.pos);
  };

  // {a, b, c} is the book's column {a, b, c}^T; {a} groups, as in LaTeX
  Parser.prototype.braces = function (opening, depth) {
    if (this.peek().kind === "}") { throw new AnswerError("syntax", "empty braces", this.peek().pos); }
    var inner = this.expression(0, depth + 1);
    if (this.peek().kind !== ",") {
      this.expectClosing("}", opening);
      return inner;
    }
    if (inner.shape !== null) { throw new AnswerError("shape", "column entries must be scalars, not matrices", opening.pos + 1); }
    this.advance();
    var entries = [inner].concat(this.entries(opening, depth, "}"));
    var rows = entries.map(function (e) { return [e]; });
    return {
      t: "mat", rows: rows, shape: [rows.length, 1],
      size: entries.reduce(function (s, e) { return s + e.size; }, 0),
      isConst: entries.every(function (e) { return e.isConst; }), approx: null,
      hasPow: entries.some(function (e) { return e.hasPow; }), symbols: unionSymbols(entries)
    };
  };

  Parser.prototype.fraction = function (token, depth) {
    var numerator = this.braces(this.advance(), depth + 1);
    if (this.peek().kind !== "{") { throw new AnswerError("syntax", "\\frac needs two groups: \\frac{a}{b}", token.pos); }
    var denominator = this.braces(this.advance(), depth + 1);
    return this.apply("/", numerator, denominator, token.pos);
  };

  Parser.prototype.transpose = function (node) {
    if (node.shape === null) { return node; }
    return composite("transpose", { a: node }, [node.shape[1], node.shape[0]], node.size, node.isConst, null, node.hasPow, [node]);
  };

  Parser.prototype.call = function (token, depth) {
    var vocabulary = this.vocabulary;
    var name = token.text;
    var fname = this.resolveFunction(name);
    if (fname === null && name === "transpose" && !has(vocabulary.aliases, name)) {
      var open = this.advance();
      var argument = this.expression(0, depth + 1);
      this.expectClosing(BRACKETS[open.kind], open);
      return this.transpose(argument);
    }
    if (fname === null) {
      if (has(vocabulary.aliases, name) || has(vocabulary.constants, name)) {
        throw new AnswerError("not_a_function", "'" + token.raw + "' is not a function: write " + token.raw + "*(...) to multiply", token.pos);
      }
      if (PYTHON_KEYWORDS.indexOf(token.raw) >= 0) {
        throw new AnswerError("not_allowed", "'" + token.raw + "' is a Python keyword and has no meaning in an answer", token.pos);
      }
      throw new AnswerError("unknown_function", "unknown function '" + token.raw + "'" + suggestion(name, vocabulary), token.pos);
    }
    var spec = FUNCTIONS[fname];
    var opening = this.advance();
    var closing = BRACKETS[opening.kind];
    var args = [];
    if (this.peek().kind === closing) {
      throw new AnswerError("wrong_arity", name + "() needs " + spec[0] + " argument(s)", token.pos);
    }
    for (;;) {
      args.push(this.expression(0, depth + 1));
      if (this.peek().kind === ",") { this.advance(); continue; }
      this.expectClosing(closing, opening);
      break;
    }
    if (args.length !== spec[0]) {
      throw new AnswerError("wrong_arity", name + "() takes " + spec[0] + " argument(s), got " + args.length, token.pos);
    }
    if (args.some(function (a) { return a.shape !== null; })) {
      throw new AnswerError("shape", name + "() cannot be applied to a matrix", token.pos);
    }
    var size = args.reduce(function (s, a) { return s + a.size; }, 0) + 1;
    this.checkSize(size, token.pos);
    var isConst = args.every(function (a) { return a.isConst; });
    var approx = null;
    if (isConst) {
      try {
        approx = spec[1].apply(null, args.map(function (a) { return a.approx; }));
      } catch (err) {
        if (err instanceof Undefined) { throw new AnswerError("undefined", name + "(...) is undefined here", token.pos); }
        throw err;
      }
      this.checkMagnitude(approx, token.pos);
    }
    return {
      t: "call", f: fname, args: args, shape: null, size: size, isConst: isConst, approx: approx,
      hasPow: args.some(function (a) { return a.hasPow; }), symbols: unionSymbols(args)
    };
  };

  Parser.prototype.matrix = function (opening, depth) {
    var dim = this.limits.max_matrix_dim;
    var rows = [];
    if (this.peek().kind === "[") {
      var rowStarts = [];
      for (;;) {
        var rowOpening = this.peek();
        if (rowOpening.kind !== "[") { throw this.unexpected(rowOpening); }
        this.advance();
        if (rows.length >= dim) { throw new AnswerError("too_large", "a matrix may have at most " + dim + " rows", rowOpening.pos); }
        rows.push(this.entries(rowOpening, depth));
        rowStarts.push(rowOpening.pos);
        if (this.peek().kind === ",") { this.advance(); continue; }
        this.expectClosing("]", opening);
        break;
      }
      for (var k = 1; k < rows.length; k++) {
        if (rows[k].length !== rows[0].length) {
          throw new AnswerError("shape", "row " + (k + 1) + " has " + rows[k].length + " entries but row 1 has " + rows[0].length, rowStarts[k]);
        }
      }
    } else {
      rows = this.entries(opening, depth).map(function (e) { return [e]; });
    }
    var all = [].concat.apply([], rows);
    return {
      t: "mat", rows: rows, shape: [rows.length, rows[0].length],
      size: all.reduce(function (s, e) { return s + e.size; }, 0),
      isConst: all.every(function (e) { return e.isConst; }), approx: null,
      hasPow: all.some(function (e) { return e.hasPow; }), symbols: unionSymbols(all)
    };
  };

  Parser.prototype.entries = function (opening, depth, closing) {
    closing = closing || "]";
    if (this.peek().kind === closing) { throw new AnswerError("syntax", "empty brackets", this.peek().pos); }
    var entries = [];
    for (;;) {
      var start = this.peek();
      if (entries.length >= this.limits.max_matrix_dim) {
        throw new AnswerError("too_large", "a matrix may have at most " + this.limits.max_matrix_dim + " columns", start.pos);
      }
      var entry = this.expression(0, depth + 1);
      if (entry.shape !== null) { throw new AnswerError("shape", "matrix entries must be scalars, not matrices", start.pos); }
      entries.push(entry);
      if (this.peek().kind === ",") { this.advance(); continue; }
      this.expectClosing(closing, opening);
      return entries;
    }
  };

  Parser.prototype.checkSize = function (size, pos) {
    if (size > this.limits.max_size) {
      throw new AnswerError("too_large", "the answer is too large to check (simplify it first)", pos);
    }
  };

  Parser.prototype.checkMagnitude = function (value, pos) {
    if (!isFinite(value) || Math.abs(value) > this.limits.max_magnitude) {
      throw new AnswerError("out_of_range", "a number in the answer is too large", pos);
    }
  };

  function composite(t, fields, shape, size, isConst, approx, hasPow, parts) {
    var node = { t: t, shape: shape, size: size, isConst: isConst, approx: approx, hasPow: hasPow, symbols: unionSymbols(parts) };
    Object.keys(fields).forEach(function (k) { node[k] = fields[k]; });
    return node;
  }

  Parser.prototype.negate = function (node, pos) {
    if (node.shape !== null) {
      var msize = node.size + node.shape[0] * node.shape[1];
      this.checkSize(msize, pos);
      return composite("neg", { a: node }, node.shape, msize, node.isConst, null, node.hasPow, [node]);
    }
    var size = node.size + 1;
    this.checkSize(size, pos);
    return composite("neg", { a: node }, null, size, node.isConst, node.isConst ? -node.approx : null, node.hasPow, [node]);
  };

  Parser.prototype.apply = function (op, a, b, pos) {
    if (op === "^") { return this.power(a, b, pos); }
    if (a.shape !== null || b.shape !== null) { return this.matrixOperation(op, a, b, pos); }
    var size = a.size + b.size + 1;
    this.checkSize(size, pos);
    if (op === "/" && b.isConst && b.approx === 0) { throw new AnswerError("undefined", "division by zero", pos); }
    var isConst = a.isConst && b.isConst;
    var approx = null;
    if (isConst) {
      var x = a.approx;
      var y = b.approx;
      approx = op === "+" ? x + y : op === "-" ? x - y : op === "*" ? x * y : x / y;
      this.checkMagnitude(approx, pos);
    }
    return composite("bin", { op: op, a: a, b: b }, null, size, isConst, approx, a.hasPow || b.hasPow, [a, b]);
  };

  Parser.prototype.matrixOperation = function (op, a, b, pos) {
    var hasPow = a.hasPow || b.hasPow;
    var isConst = a.isConst && b.isConst;
    if (op === "+" || op === "-") {
      if (a.shape === null || b.shape === null || a.shape[0] !== b.shape[0] || a.shape[1] !== b.shape[1]) {
        throw new AnswerError("shape", "cannot " + (op === "+" ? "add" : "subtract") + " " + shapeText(a.shape) + " and " + shapeText(b.shape), pos);
      }
      var size = a.size + b.size + a.shape[0] * a.shape[1];
      this.checkSize(size, pos);
      return composite("bin", { op: op, a: a, b: b }, a.shape, size, isConst, null, hasPow, [a, b]);
    }
    if (op === "/") {
      if (b.shape !== null) { throw new AnswerError("shape", "cannot divide by a matrix", pos); }
      if (b.isConst && b.approx === 0) { throw new AnswerError("undefined", "division by zero", pos); }
      return this.scale(a, b, pos, "/");
    }
    if (a.shape === null) { return this.scale(b, a, pos, "*"); }
    if (b.shape === null) { return this.scale(a, b, pos, "*"); }
    return this.matrixProduct(a, b, pos);
  };

  Parser.prototype.scale = function (matrix, scalar, pos, op) {
    var n = matrix.shape[0] * matrix.shape[1];
    var size = scalar.size * n + matrix.size + n;
    this.checkSize(size, pos);
    return composite("scale", { op: op, m: matrix, s: scalar }, matrix.shape, size, matrix.isConst && scalar.isConst, null,
      matrix.hasPow || scalar.hasPow, [matrix, scalar]);
  };

  Parser.prototype.productSize = function (aShape, aSize, bShape, bSize) {
    return bShape[1] * aSize + aShape[0] * bSize + aShape[0] * bShape[1] * aShape[1];
  };

  Parser.prototype.matrixProduct = function (a, b, pos) {
    if (a.shape[1] !== b.shape[0]) {
      throw new AnswerError("shape", "cannot multiply a " + a.shape[0] + "\u00d7" + a.shape[1] + " matrix by a " + b.shape[0] + "\u00d7" + b.shape[1] + " matrix", pos);
    }
    var size = this.productSize(a.shape, a.size, b.shape, b.size);
    this.checkSize(size, pos);
    return composite("matmul", { a: a, b: b }, [a.shape[0], b.shape[1]], size, a.isConst && b.isConst, null, a.hasPow || b.hasPow, [a, b]);
  };

  Parser.prototype.power = function (a, b, pos) {
    var limits = this.limits;
    if (b.hasPow) { throw new AnswerError("power_tower", "an exponent may not contain another power (simplify it)", pos); }
    if (b.shape !== null) { throw new AnswerError("shape", "an exponent must be a scalar", pos); }
    if (b.isConst && Math.abs(b.approx) > limits.max_exponent) {
      throw new AnswerError("exponent_too_large", "exponents may be at most " + limits.max_exponent, pos);
    }
    if (a.shape !== null) { return this.matrixPower(a, b, pos); }
    var size = a.size + b.size + 1;
    this.checkSize(size, pos);
    var isConst = a.isConst && b.isConst;
    var approx = null;
    if (isConst) {
      var x = a.approx;
      var y = b.approx;
      if (x === 0 && y < 0) { throw new AnswerError("undefined", "0 to a negative power is undefined", pos); }
      if (x < 0 && y !== Math.floor(y)) { throw new AnswerError("undefined", "a negative number to a fractional power is not real", pos); }
      if (x !== 0 && y * Math.log10(Math.abs(x)) > Math.log10(limits.max_magnitude)) {
        throw new AnswerError("out_of_range", "a number in the answer is too large", pos);
      }
      approx = Math.pow(x, y);
      this.checkMagnitude(approx, pos);
    }
    return composite("bin", { op: "^", a: a, b: b }, null, size, isConst, approx, true, [a, b]);
  };

  Parser.prototype.matrixPower = function (a, b, pos) {
    var r = a.shape[0];
    var c = a.shape[1];
    if (r !== c) { throw new AnswerError("shape", "only square matrices have powers, not " + shapeText(a.shape), pos); }
    if (!b.isConst || b.approx !== Math.floor(b.approx) || b.approx < 0) {
      throw new AnswerError("shape", "a matrix power needs a whole-number exponent \u2265 0", pos);
    }
    var p = b.approx;
    var size = r * c;
    if (p > 0) {
      size = a.size;
      for (var k = 0; k < p - 1; k++) {
        size = this.productSize(a.shape, size, a.shape, a.size);
        this.checkSize(size, pos);
      }
    }
    return composite("matpow", { a: a, p: p }, a.shape, size, p === 0 || a.isConst, null, true, p === 0 ? [] : [a]);
  };

  function parse(text, vocabulary) {
    if (typeof text !== "string") { throw new TypeError("the answer must be a string"); }
    return new Parser(text, vocabulary).parse();
  }

  // ---------------------------------------------------------------------------------------------
  // Evaluation at a point: a number, or an array of rows for a matrix
  // ---------------------------------------------------------------------------------------------

  function matmul(x, y) {
    var out = [];
    for (var i = 0; i < x.length; i++) {
      var row = [];
      for (var j = 0; j < y[0].length; j++) {
        var s = 0;
        for (var k = 0; k < y.length; k++) { s += x[i][k] * y[k][j]; }
        row.push(s);
      }
      out.push(row);
    }
    return out;
  }

  function mapMatrix(m, fn) { return m.map(function (row) { return row.map(fn); }); }

  function evaluate(node, point) {
    switch (node.t) {
      case "num": return node.value;
      case "sym": return point[node.value];
      case "neg": {
        var v = evaluate(node.a, point);
        return node.shape === null ? -v : mapMatrix(v, function (e) { return -e; });
      }
      case "call": {
        var args = node.args.map(function (a) { return evaluate(a, point); });
        return FUNCTIONS[node.f][2].apply(null, args);
      }
      case "mat": return node.rows.map(function (row) { return row.map(function (e) { return evaluate(e, point); }); });
      case "scale": {
        var m = evaluate(node.m, point);
        var s = evaluate(node.s, point);
        return mapMatrix(m, node.op === "/" ? function (e) { return e / s; } : function (e) { return s * e; });
      }
      case "matmul": return matmul(evaluate(node.a, point), evaluate(node.b, point));
      case "transpose": {
        var inner = evaluate(node.a, point);
        return inner[0].map(function (_, j) { return inner.map(function (row) { return row[j]; }); });
      }
      case "matpow": {
        var n = node.shape[0];
        if (node.p === 0) {
          var identity = [];
          for (var i = 0; i < n; i++) {
            var row = [];
            for (var j = 0; j < n; j++) { row.push(i === j ? 1 : 0); }
            identity.push(row);
          }
          return identity;
        }
        var base = evaluate(node.a, point);
        var result = base;
        for (var k = 1; k < node.p; k++) { result = matmul(result, base); }
        return result;
      }
      case "bin": {
        var x = evaluate(node.a, point);
        var y = evaluate(node.b, point);
        if (node.shape !== null) {
          return x.map(function (row, i) {
            return row.map(function (e, j) { return node.op === "+" ? e + y[i][j] : e - y[i][j]; });
          });
        }
        switch (node.op) {
          case "+": return x + y;
          case "-": return x - y;
          case "*": return x * y;
          case "/": return x / y;
          default: return Math.pow(x, y);
        }
      }
      default: throw new Error("unknown node " + node.t);
    }
  }

  // ---------------------------------------------------------------------------------------------
  // Comparison (the rules of mfm_sym.exercises.equivalence._compare)
  // ---------------------------------------------------------------------------------------------

  function formatFactor(k) {
    var scales = [[1, ""], [Math.PI, "\u03c0"]];
    for (var s = 0; s < scales.length; s++) {
      var scale = scales[s][0];
      var suffix = scales[s][1];
      for (var d = 1; d <= 12; d++) {
        var num = Math.round(k / scale * d);
        if (num !== 0 && Math.abs(num / d * scale - k) <= 1e-9 * Math.abs(k)) {
          if (!suffix) { return d === 1 ? String(num) : num + "/" + d; }
          if (d === 1) { return num === 1 ? suffix : num === -1 ? "-" + suffix : num + suffix; }
          return num + suffix + "/" + d;
        }
      }
    }
    return String(Number(k.toPrecision(6)));
  }

  var ENTRY_MESSAGES = {
    sign_error: "looks like a sign error",
    should_be_zero: "should be 0",
    should_not_be_zero: "should not be 0",
    undefined: "is undefined at some values where the expected one is defined",
    close: "is close to, but not equal to, the expected one (rounded?)",
    wrong: "is wrong"
  };

  function entryMessage(kind, factor) {
    if (kind === "constant_factor") {
      return "differs by a constant factor " + formatFactor(factor) + " (yours is " + formatFactor(factor) + " times the expected)";
    }
    return ENTRY_MESSAGES[kind];
  }

  function entry(k, cols, kind, factor) {
    return { row: Math.floor(k / cols) + 1, col: (k % cols) + 1, kind: kind, message: entryMessage(kind, factor), factor: factor === undefined ? null : factor };
  }

  // expected, student: arrays [point][entry]; shape: [r, c]; scalar: true for a scalar answer
  function compare(expected, student, shape, scalar, rtol) {
    var nPoints = expected.length;
    var nEntries = shape[0] * shape[1];
    var cols = shape[1];
    var p, k;
    var scale = expected.map(function (row) {
      var m = row.reduce(function (acc, v) { return Math.max(acc, Math.abs(v)); }, 0);
      return m === 0 ? 1 : m;
    });
    var undefinedEntries = [];
    for (k = 0; k < nEntries; k++) {
      for (p = 0; p < nPoints; p++) {
        if (!isFinite(student[p][k])) { undefinedEntries.push(entry(k, cols, "undefined")); break; }
      }
    }
    if (undefinedEntries.length) {
      return {
        status: "incorrect", kind: "undefined", entries: undefinedEntries, factor: null,
        message: "the answer is undefined (a division by zero, a root or log of a negative number?) at some " +
                 "values of the symbols where the expected answer is defined"
      };
    }
    function reference(p, k) { return Math.max(Math.abs(expected[p][k]), scale[p]); }
    function difference(p, k) { return Math.abs(student[p][k] - expected[p][k]); }
    function ok(p, k) { return difference(p, k) <= rtol * reference(p, k); }
    var wrong = [];
    for (k = 0; k < nEntries; k++) {
      for (p = 0; p < nPoints; p++) { if (!ok(p, k)) { wrong.push(k); break; } }
    }
    if (!wrong.length) { return { status: "correct", kind: null, entries: [], factor: null, message: "the answer is correct" }; }
    var allClose = wrong.every(function (k) {
      for (var p = 0; p < nPoints; p++) { if (difference(p, k) > Math.sqrt(rtol) * reference(p, k)) { return false; } }
      return true;
    });
    if (allClose) {
      return {
        status: "close", kind: "close", factor: null, message: "",
        entries: wrong.map(function (k) { return entry(k, cols, "close"); })
      };
    }
    var ratioTol = Math.max(1e-6, 100 * rtol);
    function allPoints(test) { for (var p = 0; p < nPoints; p++) { if (!test(p)) { return false; } } return true; }
    var zeroExpected = [];
    for (k = 0; k < nEntries; k++) {
      zeroExpected.push(allPoints(function (p) { return Math.abs(expected[p][k]) <= rtol * scale[p]; }));
    }
    var feedback = wrong.map(function (k) {
      if (zeroExpected[k]) { return entry(k, cols, "should_be_zero"); }
      if (allPoints(function (p) { return Math.abs(student[p][k]) <= rtol * scale[p]; })) { return entry(k, cols, "should_not_be_zero"); }
      if (allPoints(function (p) { return difference(p, k) <= ROUNDED * reference(p, k); })) { return entry(k, cols, "close"); }
      var ratios = [];
      var zeroPointsOk = true;
      for (var p = 0; p < nPoints; p++) {
        if (Math.abs(expected[p][k]) > rtol * scale[p]) { ratios.push(student[p][k] / expected[p][k]); }
        else if (!ok(p, k)) { zeroPointsOk = false; }
      }
      if (!zeroPointsOk) { return entry(k, cols, "wrong"); }
      if (ratios.every(function (r) { return Math.abs(r + 1) <= ratioTol; })) { return entry(k, cols, "sign_error"); }
      if (ratios.every(function (r) { return Math.abs(r - ratios[0]) <= ratioTol * Math.abs(ratios[0]); })) {
        return entry(k, cols, "constant_factor", ratios[0]);
      }
      return entry(k, cols, "wrong");
    });
    if (scalar || nEntries === 1) {
      var e = feedback[0];
      return {
        status: "incorrect", kind: e.kind, entries: feedback, factor: e.factor,
        message: "the answer is not equal to the expected one" + (e.kind !== "wrong" ? ": it " + e.message : "")
      };
    }
    var nonzero = [];
    for (k = 0; k < nEntries; k++) { if (!zeroExpected[k]) { nonzero.push(k); } }
    var sameSet = nonzero.length === wrong.length && nonzero.every(function (k, i) { return wrong[i] === k; });
    var kinds = feedback.map(function (f) { return f.kind; });
    var only = function (kind) { return kinds.every(function (x) { return x === kind; }); };
    if (sameSet && only("sign_error")) {
      return { status: "incorrect", kind: "sign_error", entries: feedback, factor: null, message: "every non-zero entry has the wrong sign: it looks like a sign error" };
    }
    if (sameSet && only("constant_factor")) {
      var k0 = feedback[0].factor;
      if (feedback.every(function (f) { return Math.abs(f.factor - k0) <= ratioTol * Math.abs(k0); })) {
        return { status: "incorrect", kind: "constant_factor", entries: feedback, factor: k0, message: "the whole answer differs by a constant factor " + formatFactor(k0) };
      }
    }
    var listed = feedback.map(function (f) { return "(" + f.row + "," + f.col + ") " + f.message; }).join(", ");
    return {
      status: "incorrect", kind: "wrong_entries", entries: feedback, factor: null,
      message: "wrong " + (feedback.length === 1 ? "entry" : "entries") + ": " + listed
    };
  }

  // ---------------------------------------------------------------------------------------------
  // check()
  // ---------------------------------------------------------------------------------------------

  function vocabularyOf(expected) {
    if (!expected || expected.format !== EXPORT_FORMAT) {
      throw new Error("expected must come from export_for_browser (format " + EXPORT_FORMAT + ")");
    }
    var limits = {};
    Object.keys(DEFAULT_LIMITS).forEach(function (k) {
      limits[k] = expected.limits && has(expected.limits, k) ? expected.limits[k] : DEFAULT_LIMITS[k];
    });
    var aliases = {};
    if (expected.aliases) { Object.keys(expected.aliases).forEach(function (k) { aliases[k] = expected.aliases[k]; }); }
    else { expected.symbols.forEach(function (name, i) { aliases[name] = i; }); }
    return {
      aliases: aliases,
      names: expected.symbols,
      functions: (expected.functions || Object.keys(FUNCTIONS)).slice().sort(byCodePoint),
      constants: expected.constants || { pi: Math.PI },
      limits: limits
    };
  }

  function shapeTextOf(shape, scalar) {
    if (scalar) { return "a scalar"; }
    var r = shape[0];
    var c = shape[1];
    var kind = c === 1 && r > 1 ? " (a column vector)" : r === 1 && c > 1 ? " (a row vector)" : "";
    return "a " + r + "\u00d7" + c + " matrix" + kind;
  }

  // a verdict whose message ends with the stage that decided it, as in Python
  function verdict(status, message, extra, nPoints) {
    var v = { status: status, message: message, kind: null, entries: [], hints: [], factor: null, code: null, position: null, method: "numeric" };
    Object.keys(extra || {}).forEach(function (k) { v[k] = extra[k]; });
    v.message += " (stage: " + STAGES[v.method].replace("{n}", String(nPoints)) + ")";
    return v;
  }

  function flatten(value) {
    return Array.isArray(value) ? [].concat.apply([], value) : [value];
  }

  function check(studentText, expected) {
    var vocabulary = vocabularyOf(expected);
    var nPoints = expected.min_points || expected.points.length;
    var ast;
    try {
      ast = parse(studentText, vocabulary);
    } catch (err) {
      if (err instanceof AnswerError) {
        return verdict("invalid", err.toString(), { code: err.code, position: err.position, method: "parse" }, nPoints);
      }
      throw err;
    }
    var expectedShape = expected.shape;
    var studentShape = ast.shape || [1, 1];
    if (studentShape[0] !== expectedShape[0] || studentShape[1] !== expectedShape[1]) {
      return verdict("incorrect", "expected " + shapeTextOf(expectedShape, expected.scalar) + ", got " + shapeTextOf(studentShape, ast.shape === null),
        { kind: "shape", method: "shape" }, nPoints);
    }
    var studentValues = expected.points.map(function (point) { return flatten(evaluate(ast, point)); });
    var outcome = compare(expected.values, studentValues, expectedShape, !!expected.scalar, expected.rtol);
    if (outcome.status === "close") {
      return verdict("undecided", "the answer is close to the expected one, but not within the tolerance (the exact stage runs in Python only)",
        { kind: "close", entries: outcome.entries }, nPoints);
    }
    if (outcome.status === "correct") {
      if (expected.points.length < (expected.min_points || 1)) {
        return verdict("undecided", "the answer matches at too few points to be sure", {}, nPoints);
      }
      return verdict("correct", "the answer is correct", {}, nPoints);
    }
    var studentNames = ast.symbols.map(function (i) { return expected.symbols[i]; });
    var expectedNames = expected.expected_symbols || [];
    var rotationNames = expected.rotation_symbols || [];  // entries of a rotation are not independent
    var named = expected.symbols.filter(function (name) { return rotationNames.indexOf(name) < 0; });
    var hints = [];
    named.forEach(function (name) {
      if (studentNames.indexOf(name) >= 0 && expectedNames.indexOf(name) < 0) {
        hints.push("your answer contains " + name + ", which the expected answer does not depend on");
      }
    });
    named.forEach(function (name) {
      if (expectedNames.indexOf(name) >= 0 && studentNames.indexOf(name) < 0) {
        hints.push("the expected answer depends on " + name + ", which your answer does not contain");
      }
    });
    return verdict("incorrect", outcome.message, { kind: outcome.kind, entries: outcome.entries, factor: outcome.factor, hints: hints }, nPoints);
  }

  return {
    EXPORT_FORMAT: EXPORT_FORMAT,
    ERROR_CODES: ERROR_CODES,
    DEFAULT_LIMITS: DEFAULT_LIMITS,
    GREEK_LETTERS: GREEK_LETTERS,
    PYTHON_KEYWORDS: PYTHON_KEYWORDS,
    FUNCTION_ALIASES: FUNCTION_ALIASES,
    FUNCTION_NAMES: Object.keys(FUNCTIONS),
    AnswerError: AnswerError,
    parse: parse,
    evaluate: evaluate,
    compare: compare,
    formatFactor: formatFactor,
    displayName: displayName,
    check: check
  };
});
