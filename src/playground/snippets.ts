/**
 * Code that draws what the playground shows, to copy: the npm package's renderer, the
 * custom element, and the ShaderToy snippet, each with the current parameters.
 */
import { presets } from '../core/shading.js';
import { chunks } from '../library/glsl.js';
import { shaderToySnippet } from '../library/shadertoy.js';
import { changedFields, decimal, shadingFieldText, type PlaygroundState } from './params.js';
import { laidWall, openingsCode } from './openings.js';

/** The kinds of snippet. */
export const SNIPPETS = ['npm', 'element', 'shadertoy'] as const;
export type SnippetKind = (typeof SNIPPETS)[number];

const js = (v: number) => (v === Infinity ? 'Infinity' : String(v));

/** The renderer options of `s` as a TypeScript object literal (the preset by name, changed fields over it). */
function optionsLiteral(s: PlaygroundState): string {
  const changed = changedFields(s);
  const shading = changed.length === 0
    ? `'${s.preset}'`
    : `{ ...presets.${s.preset}, ${changed.map((n) => `${n}: ${JSON.stringify(s.shading[n])}`).join(', ')} }`;
  const tileable = s.tileable ? `, tileable: { width: ${s.tileable.width}, height: ${s.tileable.height} }` : '';
  return `{ seed: ${s.seed}, colors: ${s.colors}, maxLine: ${js(s.maxLine)}, view: '${s.view}', samples: ${s.samples}${s.antialias ? '' : ', antialias: false'}, shading: ${shading}${tileable} }`;
}

/** The snippet of `kind` for state `s`. */
export function snippet(kind: SnippetKind, s: PlaygroundState): string {
  const changed = changedFields(s);
  // The openings (not on a tileable wall, which draws none): the wall laid around them, in code.
  const laid = s.openings.length && !s.tileable ? openingsCode(s) : null;
  if (kind === 'npm') {
    const names = [...(changed.length ? ['presets'] : []), ...(laid?.imports ?? [])];
    const imports = names.length ? `import { ${names.join(', ')} } from 'stochastic-wall';\n` : '';
    const options = optionsLiteral(s);
    return `// npm install stochastic-wall
${imports}import { createWallRenderer } from 'stochastic-wall/render';

const canvas = document.querySelector('canvas');
${laid ? `// The wall laid around the openings drawn (docs/OPENINGS.md).\nconst openings = ${laid.code};\n` : ''}const wall = createWallRenderer(canvas, ${laid ? `${options.slice(0, -2)}, openings }` : options});
wall.resize(Math.round(canvas.clientWidth * devicePixelRatio), Math.round(canvas.clientHeight * devicePixelRatio));
// scale: canvas pixels per cell height (the playground's ${s.scale} CSS pixels, times devicePixelRatio).
wall.render({ x: ${s.x}, y: ${s.y}, scale: ${s.scale} * devicePixelRatio });
`;
  }
  if (kind === 'element') {
    const note = (changed.length
      ? `\n<!-- The element takes a preset's name; for the changed fields (${changed.join(', ')}) use the npm snippet, or: ${changed.map((n) => `${n}=${shadingFieldText(n, s.shading)}`).join(' ')} -->`
      : '') + (s.tileable ? '\n<!-- The element draws the unbounded wall; for the tileable one use the npm snippet. -->' : '');
    const script = laid
      ? `<script type="module">
import 'stochastic-wall/element';
import { ${laid.imports.join(', ')} } from 'stochastic-wall';
// The element takes the wall laid around the openings as a property.
document.querySelector('stochastic-wall').openings = ${laid.code};
</script>`
      : `<script type="module">import 'stochastic-wall/element';</script>`;
    return `${script}
<stochastic-wall seed="${s.seed}" colors="${s.colors}" max-line="${js(s.maxLine)}" view="${s.view}" samples="${s.samples}"${s.antialias ? '' : ' antialias="false"'} shading="${s.preset}" x="${decimal(s.x)}" y="${decimal(s.y)}" scale="${decimal(s.scale)}" interactive style="width: 100%; height: 400px"></stochastic-wall>${note}
`;
  }
  const toy = shaderToySnippet(chunks, { ...s, preset: changed.length ? undefined : s.preset, shading: changed.length ? s.shading : presets[s.preset], openings: s.tileable ? null : laidWall(s) });
  // A tileable wall needs its edge map, a texture no ShaderToy snippet can hold.
  return s.tileable ? `// This is the unbounded wall: the tileable one needs its edge map (a texture); use the npm snippet.\n${toy}` : toy;
}
