/**
 * WGSL's min, max and clamp written as selects in the WGSL the package ships (the
 * library and chunks of stochastic-wall/wgsl, dist/stochastic-wall.wgsl); the commented
 * twins in shaders/*.wgsl keep the built-ins, as their GLSL twins do. Why: on SwiftShader
 * (headless Chromium's WebGPU) the built-ins cost several times GLSL's same calls and a
 * select of a comparison about half as much as the built-in, and the surface is full of
 * them (docs/WGSL.md, "What the WGSL costs", measured by npm run bench). The values are the built-ins' as WGSL defines them (min(a, b) is b when
 * b < a, else a; max(a, b) is b when a < b, else a; clamp(e, lo, hi) is
 * min(max(e, lo), hi)) for every input that is not NaN, and the library makes none.
 */

const CALL = /\b(min|max|clamp)\(/g;
const ARITY = { min: 2, max: 2, clamp: 3 } as const;

/** `wgsl` with every min, max and clamp call rewritten as selects (nested calls too); comments kept as they are. */
export function minMaxAsSelects(wgsl: string): string {
  let out = '';
  let at = 0;
  for (;;) {
    const next = nextCall(wgsl, at);
    if (!next) return out + wgsl.slice(at);
    out += wgsl.slice(at, next.index);
    const { args, end } = callArguments(wgsl, next.open);
    const name = next.name;
    if (args.length !== ARITY[name]) throw new Error(`minMaxAsSelects: ${name}( with ${args.length} arguments at ${wgsl.slice(next.index, end).slice(0, 80)}`);
    const [a, b, c] = args.map((s) => operand(minMaxAsSelects(s.trim())));
    out += name === 'min' ? minOf(a!, b!) : name === 'max' ? maxOf(a!, b!) : minOf(operand(maxOf(a!, b!)), c!);
    at = end;
  }
}

const minOf = (a: string, b: string) => `select(${a}, ${b}, ${b} < ${a})`;
const maxOf = (a: string, b: string) => `select(${a}, ${b}, ${a} < ${b})`;

/** An expression as an operand of < and of select: bare when a name, a member or a number, else in parentheses. */
const operand = (e: string) => (/^([\w.]+|\d[\d.]*(e-?\d+)?[fu]?)$/.test(e) ? e : `(${e})`);

/** The next min, max or clamp call at or after `from` outside comments: where its name starts and its ( is. */
function nextCall(text: string, from: number): { index: number; open: number; name: keyof typeof ARITY } | null {
  CALL.lastIndex = from;
  for (let m = CALL.exec(text); m; m = CALL.exec(text)) {
    const lineStart = text.lastIndexOf('\n', m.index) + 1;
    if (text.slice(lineStart, m.index).includes('//')) continue;
    return { index: m.index, open: CALL.lastIndex - 1, name: m[1] as keyof typeof ARITY };
  }
  return null;
}

/** The arguments of the call whose ( is at `open` (split at its own commas) and the index after its ). */
function callArguments(text: string, open: number): { args: string[]; end: number } {
  const args: string[] = [];
  let depth = 0;
  let start = open + 1;
  for (let k = open; k < text.length; k++) {
    const ch = text[k];
    if (ch === '(') depth++;
    else if (ch === ')' && --depth === 0) {
      args.push(text.slice(start, k));
      return { args, end: k + 1 };
    } else if (ch === ',' && depth === 1) {
      args.push(text.slice(start, k));
      start = k + 1;
    }
  }
  throw new Error(`minMaxAsSelects: no ) closes the call at ${text.slice(open - 5, open + 60)}`);
}

/** Chunks as the package ships them: each through minMaxAsSelects. */
export function shippedWgsl(chunks: Readonly<Record<string, string>>): Readonly<Record<string, string>> {
  return Object.freeze(Object.fromEntries(Object.entries(chunks).map(([name, text]) => [name, minMaxAsSelects(text)])));
}
