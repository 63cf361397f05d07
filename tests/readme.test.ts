// README.md as npm shows it: install and a first wall on the opening screen; every link
// absolute (the package's repository) or to a heading of the page, and pointing at a
// file this repository has; package.json's repository, homepage and bugs set.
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

  it('opens with the install and a first wall, then what runs where', () => {
    const opening = readme.split('\n').slice(0, 40).join('\n');
    expect(opening).toContain('npm install stochastic-wall three');
    expect(opening).toContain('```ts three');
    expect(readme.indexOf('## What runs where')).toBeLessThan(readme.indexOf('## Use'));
    // The contributor material comes after the user's.
    expect(readme.indexOf('## Developing: the two commands')).toBeGreaterThan(readme.indexOf('## Examples'));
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
