import { chromium } from '@playwright/test';
import { createServer } from 'vite';
const server = await createServer({ root: '/work/main', server: { port: 4178, strictPort: true, host: '127.0.0.1' }, logLevel: 'error' });
await server.listen();
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--use-angle=swiftshader','--enable-unsafe-swiftshader','--no-sandbox','--disable-background-networking'] });
const page = await browser.newPage();
await page.goto('http://127.0.0.1:4178/bench/pages/frames.html');
await page.waitForFunction(() => (window as any).frameBench?.ready);
const head = 'precision highp float;\nprecision highp int;\n#include <tiling>\nout vec4 o;\n';
const h2 = 'precision highp float;\nprecision highp int;\n#define WALL_DAPPING_KIND 1\n#include <shading>\nout vec4 o;\nuniform vec3 u_params;\n';
const h3 = 'precision highp float;\nprecision highp int;\n#include <hash>\nout vec4 o;\n';
const alt = `float mP(float t){ float r = t - 4093.0*floor(t*(1.0/4093.0)); r += r < 0.0 ? 4093.0 : 0.0; r -= r >= 4093.0 ? 4093.0 : 0.0; return r; }
float mQ(float t){ float r = t - 4091.0*floor(t*(1.0/4091.0)); r += r < 0.0 ? 4091.0 : 0.0; r -= r >= 4091.0 ? 4091.0 : 0.0; return r; }
vec2 h2(vec2 p, vec2 key){ float a = mP(p.x), b = mQ(p.y), xb = mQ(p.x), ya = mP(p.y);
 b = mQ(b + a*(a+1.0) + key.y); a = mP(a + b*(b+3.0) + ya); b = mQ(b + a*(a+5.0) + xb); a = mP(a + b*(b+7.0) + key.x); return vec2(a,b); }
`;
const variants: Record<string, string> = {
  hash9: h3 + 'void main(){ vec2 c = floor(gl_FragCoord.xy/32.0); vec2 s = vec2(0); for (int i=0;i<9;i++) s += wallHash(c + vec2(float(i),0.0), vec2(1,2)); o = vec4(s/8000.0,0,1);} ',
  hash9recip: h3 + alt + 'void main(){ vec2 c = floor(gl_FragCoord.xy/32.0); vec2 s = vec2(0); for (int i=0;i<9;i++) s += h2(c + vec2(float(i),0.0), vec2(1,2)); o = vec4(s/8000.0,0,1);} ',
  empty: h3 + 'void main(){ o = vec4(gl_FragCoord.xy/512.0,0,1);} ',
};
for (const [name, src] of Object.entries(variants)) {
  const ms = await page.evaluate(({ src }) => (window as any).frameBench.timeShader(src, 512, 384, 5, { u_params: [1, 4, 2], u_origin: [100, -40], u_offset: [0.25 - 8, -0.5 - 6], u_scale: 1 / 32 }), { src });
  console.log(name, ms.toFixed(1));
}
await browser.close(); await server.close();
