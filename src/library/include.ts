/**
 * The include resolver of the GLSL chunks: `#include <name>` pastes chunk `name`
 * once; a missing chunk throws. Pure, so Node scripts can use it on files they read.
 */

/**
 * GLSL without its comments and blank lines, for the strings the package ships (the raw
 * chunk files keep them). GLSL has no string literals, so a // or /* always starts a
 * comment; a line comment ends at the newline, which is kept.
 */
export function stripComments(glsl: string): string {
  return glsl
    .replace(/\/\*[\s\S]*?\*\//g, '')
    .replace(/[ \t]*\/\/.*$/gm, '')
    .replace(/\n[ \t]*(?=\n)/g, '')
    .replace(/^\n+/, '');
}

/**
 * `source` with every `#include <name>` replaced by the chunk, recursively, each chunk
 * pasted once; throws naming the chunk and its includer when one is missing.
 */
export function resolveIncludes(source: string, chunks: Readonly<Record<string, string>>, done = new Set<string>(), from = 'source'): string {
  return source.replace(/^[ \t]*#include\s+<([\w-]+)>[ \t]*$/gm, (_, name: string) => {
    const chunk = chunks[name];
    if (chunk === undefined) {
      throw new Error(`#include <${name}> in ${from}: no such chunk (have: ${Object.keys(chunks).sort().join(', ')})`);
    }
    if (done.has(name)) return `// <${name}> already included`;
    done.add(name);
    return `// ---- <${name}> ----\n${resolveIncludes(chunk, chunks, done, name)}`;
  });
}

/**
 * The WGSL library: every chunk, each once, its includes resolved. WGSL declarations may
 * come in any order, so a chunk's includes only say what it needs; the text is one
 * module-scope block that a user pastes in front of their own.
 */
export function buildWgslLibrary(chunks: Readonly<Record<string, string>>): string {
  const all = Object.keys(chunks).map((name) => `#include <${name}>`).join('\n');
  return `// stochastic-wall: WGSL library of procedural Wang-tile walls (Derouet-Jourdan, Salvati, Jonchier 2017)\n${resolveIncludes(all, chunks, new Set(), 'library')}`;
}

/**
 * WGSL text with the overrides named in `values` declared as constants of those values
 * (`override WALL_FEATURES: u32 = ...;` becomes `const WALL_FEATURES: u32 = 5u;`), for a
 * host that sets no pipeline constants (three's node materials). Throws naming an
 * override the text lacks or a value its type cannot hold.
 */
export function fixOverrides(wgsl: string, values: Readonly<Record<string, number | boolean>>): string {
  let text = wgsl;
  for (const [name, value] of Object.entries(values)) {
    const re = new RegExp(`^override ${name}: (bool|u32|i32|f32) = [^;]*;`, 'm');
    const m = re.exec(text);
    if (!m) throw new Error(`the WGSL has no override ${name}`);
    const type = m[1]!;
    const ok = type === 'bool' ? typeof value === 'boolean' : typeof value === 'number' && Number.isFinite(value) && (type === 'f32' || (Number.isInteger(value) && (type === 'i32' || value >= 0)));
    if (!ok) throw new RangeError(`override ${name} is ${type}, got ${String(value)}`);
    const literal = type === 'u32' ? `${value}u` : type === 'f32' ? `${Number.isInteger(value) ? `${value}.0` : String(value)}` : String(value);
    text = text.replace(re, `const ${name}: ${type} = ${literal};`);
  }
  return text;
}
