import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { isUnusedFace, UNUSED_FACE_COMMANDS, woff2OnlyCss } from '../../../scripts/woff2Only';

const faces = (css: string) => css.match(/@font-face\s*\{[^}]*\}/g) ?? [];

describe('woff2OnlyCss (KaTeX fonts: woff2 only)', () => {
  const katex = readFileSync('node_modules/katex/dist/katex.min.css', 'utf8');

  const unused = isUnusedFace;

  it("keeps each of KaTeX's faces the app uses with its woff2 source and nothing else", () => {
    const before = faces(katex);
    const after = faces(woff2OnlyCss(katex));
    expect(before.length).toBeGreaterThan(10);
    // Caligraphic ×2, Fraktur ×2, Script; SansSerif bold and italic; Math and Main bold italic
    expect(before.filter(unused).length).toBe(9);
    // the faces the app's TeX uses stay: Main regular, bold and italic, Math italic
    for (const [family, weight, style] of [
      ['KaTeX_Main', '400', 'normal'],
      ['KaTeX_Main', '700', 'normal'],
      ['KaTeX_Main', '400', 'italic'],
      ['KaTeX_Math', '400', 'italic'],
    ] as const)
      expect(
        after.some(
          (f) => f.includes(family) && f.includes(`font-weight:${weight}`) && f.includes(`font-style:${style}`),
        ),
        `${family} ${weight} ${style}`,
      ).toBe(true);
    expect(before.filter((f) => /font-family:"?KaTeX_SansSerif"?;/.test(f) && !unused(f))).toHaveLength(1);
    expect(after.length).toBe(before.length - 9);
    expect(after.filter(unused)).toEqual([]);
    for (const face of after) {
      expect(face).toMatch(/src:url\(fonts\/KaTeX_[\w-]+\.woff2\) format\("woff2"\)[;}]/);
      expect(face).not.toMatch(/\.woff\)|\.ttf\)|truetype|format\("woff"\)/);
    }
    // the rest of the stylesheet is untouched
    expect(woff2OnlyCss(katex).replace(/@font-face\{[^}]*\}/g, '')).toBe(katex.replace(/@font-face\{[^}]*\}/g, ''));
  });

  it('reads the format from the extension when there is no hint, and keeps a face with no woff2 as it was', () => {
    const css = '@font-face{font-family:A;src:url(\'a.ttf\'),url("a.woff2?v=1"),url(a.woff)}';
    expect(woff2OnlyCss(css)).toBe('@font-face{font-family:A;src:url("a.woff2?v=1")}');
    const none = '@font-face{font-family:B;src:url(b.woff) format("woff"),url(b.ttf) format("truetype")}';
    expect(woff2OnlyCss(none)).toBe(none);
  });

  it('leaves out only faces no TeX of the app needs (no \\mathcal, \\mathfrak, \\mathscr in src/)', () => {
    const files = (dir: string): string[] =>
      readdirSync(dir, { withFileTypes: true }).flatMap((d) =>
        d.isDirectory() ? files(join(dir, d.name)) : d.name.endsWith('.ts') ? [join(dir, d.name)] : [],
      );
    const users = files('src').filter((f) => UNUSED_FACE_COMMANDS.test(readFileSync(f, 'utf8')));
    expect(users).toEqual([]);
    expect(UNUSED_FACE_COMMANDS.test(String.raw`\mathcal{B}`)).toBe(true);
    expect(UNUSED_FACE_COMMANDS.test(String.raw`\mathbf{x \mathsf{T}}`)).toBe(true);
    expect(UNUSED_FACE_COMMANDS.test(String.raw`\mathbf{G}^{\mathsf{T}}`)).toBe(false);
    expect(UNUSED_FACE_COMMANDS.test(String.raw`\boldsymbol{\kappa}`)).toBe(true);
    expect(UNUSED_FACE_COMMANDS.test(String.raw`\textbf{a \textit{b}}`)).toBe(true);
  });
});
