// README.md as npm shows it: a package page of at most 450 lines, its contents first, the
// install and a first wall, then the two commands; every link absolute (the package's
// repository) or to a heading of the page, and pointing at a file this repository has;
// package.json's repository, homepage and bugs set.
import { describe, expect, it } from 'vitest';
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

const root = join(__dirname, '..');
const readme = readFileSync(join(root, 'README.md'), 'utf8');
const pkg = JSON.parse(readFileSync(join(root, 'package.json'), 'utf8')) as { repository: { url: string }; homepage: string; bugs: { url: string } };
const repo = pkg.repository.url.replace(/^git\+/, '').replace(/\.git$/, '');
/** GitHub's anchor of a heading: lower case, punctuation dropped, spaces as hyphens. */
const anchor = (heading: string) => heading.toLowerCase().replace(/[^\w\- ]/g, '').replace(/ /g, '-');

describe('README.md for npm', () => {
  it('names the repository, its homepage and its issues in package.json', () => {
    expect(repo).toMatch(/^https:\/\/github\.com\/[\w.-]+\/[\w.-]+$/);
    expect(pkg.homepage).toBe(`${repo}#readme`);
    expect(pkg.bugs.url).toBe(`${repo}/issues`);
  });

  it('is a package page: at most 450 lines, a table of contents, the install and a first wall, then the two commands', () => {
    const lines = readme.split('\n');
    expect(lines.length).toBeLessThanOrEqual(450);
    const headings = [...readme.matchAll(/^## (.*)$/gm)].map((m) => m[1]!);
    // The table of contents names every section, in order.
    const contents = [...readme.slice(0, readme.indexOf('\n## ')).matchAll(/^- \[(.*)\]\(#([^)]*)\)$/gm)];
    expect(contents.map((m) => m[1]!.replace(/`/g, ''))).toEqual(headings.map((h) => h.replace(/`/g, '')));
    expect(contents.map((m) => m[2])).toEqual(headings.map(anchor));
    expect(headings[0]).toBe('Install and a first wall');
    expect(headings[1]).toBe('Developing: the two commands');
    const opening = readme.slice(readme.indexOf('## Install and a first wall'));
    expect(opening.slice(0, 200)).toContain('npm install stochastic-wall three');
    expect(opening.indexOf('```ts three')).toBeLessThan(400);
    // The two commands, and how long the test takes, within the first 120 lines.
    const top = lines.slice(0, 120).join('\n');
    expect(top).toMatch(/^npm start +#/m);
    expect(top).toMatch(/^npm test +#/m);
    expect(top).toMatch(/`npm test`\s+takes about \d+ minutes/);
  });

  it('its first three.js example is a whole page: a renderer, a scene, a camera, a light, and a frame loop', () => {
    const code = /```ts three\n([\s\S]*?)```/.exec(readme)![1]!;
    for (const part of ['new THREE.WebGLRenderer(', 'document.body.append(renderer.domElement)', 'new THREE.Scene()', 'new THREE.PerspectiveCamera(', 'Light(', 'scene.add(', 'renderer.setAnimationLoop(']) expect(code).toContain(part);
  });

  it('links absolutely into the repository, to files it has, or to a heading of the page', () => {
    const headings = new Set([...readme.matchAll(/^#+ (.*)$/gm)].map((m) => anchor(m[1]!)));
    const links = [...readme.replace(/```[\s\S]*?```/g, '').matchAll(/(!?)\[[^\]]*\]\(([^)\s]+)\)/g)];
    expect(links.length).toBeGreaterThan(20);
    const raw = repo.replace('https://github.com/', 'https://raw.githubusercontent.com/') + '/main/';
    for (const [, image, target] of links) {
      if (target!.startsWith('#')) {
        expect(headings, target).toContain(target!.slice(1));
        continue;
      }
      const path = image ? target!.startsWith(raw) && target!.slice(raw.length) : /^(?:blob|tree)\/main\/(.*)$/.exec(target!.startsWith(`${repo}/`) ? target!.slice(repo.length + 1) : '')?.[1];
      expect(path, `${target} is not a link into ${repo}`).toBeTruthy();
      expect(existsSync(join(root, (path as string).replace(/#.*$/, ''))), `${target}: no such file here`).toBe(true);
    }
  });
});
