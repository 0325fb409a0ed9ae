/**
 * The TikZ export compiles with pdflatex (run by `npm run test:tikz`, which needs pdflatex with
 * TikZ and the standalone class — Debian: texlive-latex-base texlive-pictures texlive-latex-extra).
 * Not part of `npm test`: a machine without TeX fails here loudly instead of skipping.
 */
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { fitView } from '../../src/math/space';
import { createDisplayList, fillDisplayList } from '../../src/model/display/display';
import { figureTexts } from '../../src/model/figures/figureText';
import { sceneTikz } from '../../src/model/figures/figureTikz';
import type { AppState } from '../../src/model/state/intents';
import { defaultScene, WORLD_FRAME } from '../../src/model/state/scene';
import { createStore, initialState } from '../../src/model/state/store';

function atStep(step: number, extra: Partial<AppState> = {}): AppState {
  const store = createStore(initialState(defaultScene()));
  store.dispatch({ type: 'setStep', step });
  return { ...store.state, ...extra };
}

const compile = (tex: string): { ok: boolean; log: string; pdf: Buffer | null } => {
  const dir = mkdtempSync(join(tmpdir(), 'hermite-tikz-'));
  writeFileSync(join(dir, 'figure.tex'), tex);
  try {
    execFileSync('pdflatex', ['-interaction=nonstopmode', '-halt-on-error', '-no-shell-escape', 'figure.tex'], {
      cwd: dir,
      stdio: 'pipe',
      timeout: 60_000,
    });
    return { ok: true, log: readFileSync(join(dir, 'figure.log'), 'utf8'), pdf: readFileSync(join(dir, 'figure.pdf')) };
  } catch {
    let log = '';
    try {
      log = readFileSync(join(dir, 'figure.log'), 'utf8');
    } catch {}
    return { ok: false, log, pdf: null };
  }
};

describe('Copy TikZ compiles with pdflatex', () => {
  const cases: [string, AppState][] = [
    ['explore', atStep(0)],
    ['linear step', atStep(1)],
    ['weights, projector and an exercise target', atStep(8, { showWeights: true, projector: true, exercise: 'match' })],
  ];
  for (const [name, state] of cases)
    it(`${name}: one page, no errors`, () => {
      const v = fitView(WORLD_FRAME, 960, 640, 1);
      const list = fillDisplayList(createDisplayList(), state, v);
      const tex = sceneTikz(list, v, figureTexts(state, v), { title: 'Hermite Lab & <figure> 100% $x$ #1' });
      const r = compile(tex);
      expect(r.log.split('\n').filter((l) => l.startsWith('!'))).toEqual([]);
      expect(r.ok).toBe(true);
      expect(r.log).toMatch(/Output written on figure\.pdf \(1 page/);
      expect(r.pdf?.subarray(0, 5).toString()).toBe('%PDF-');
    });
});
