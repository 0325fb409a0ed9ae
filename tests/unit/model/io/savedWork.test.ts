/** What is kept for the user: readable autosaves, earlier work displaced by links, recovery slots. */
import { describe, expect, it } from 'vitest';
import { fitsInLink, type LinkState, linkFor, parseLink } from '../../../../src/model/io/link';
import {
  displace,
  EARLIER_LIMIT,
  earlierFrom,
  earlierText,
  earlierTexts,
  keepText,
  keepWork,
  MAX_SAVED_LENGTH,
  otherTabsSave,
  RECOVERY_KEY,
  RECOVERY_SLOTS,
  readSave,
  recoverySlot,
  restoreTop,
  sameWork,
  saveText,
} from '../../../../src/model/io/savedWork';
import { stepNumber } from '../../../../src/model/lessons/lecture';
import { stepOwnScene } from '../../../../src/model/state/lessonScenes';
import { defaultScene, sceneSegment } from '../../../../src/model/state/scene';

const link = (hash: string): LinkState => {
  const r = parseLink(hash);
  if (!r.ok) throw new Error(r.errors.join(' '));
  return r.value;
};
const A = link('p0=-1,-1&p1=1,1&dp0=1,0&dp1=1,0');
const B = link('p0=0,0&p1=1,0&dp0=0,1&dp1=0,1');
const C = link('p0=0,0.5&p1=1.5,0&dp0=2,2&dp1=-2,2');
const B2 = link('p0=0,0.75&p1=1,0&dp0=0,1&dp1=0,1'); // B, edited
const p0 = (l: LinkState | undefined) => (l ? sceneSegment(l.scene).p0 : undefined);

/** A manual spline of `n` knots at full float precision (the longest texts the app writes). */
function longSpline(n: number): LinkState {
  const d = defaultScene();
  const knots = Array.from({ length: n }, (_, i) => ({
    p: [i * 0.123456789012 - 20, Math.sin(i) * 3.33333333333] as const,
    in: [Math.cos(i) / 3, 0.777777777777] as const,
    out: [Math.cos(i) / 3, 0.777777777777] as const,
    join: 'C1' as const,
  }));
  return { scene: { ...d, spline: { ...d.spline, knots } }, step: 0, projector: false, exercise: null };
}

describe('readSave: whatever the app writes, it reads back', () => {
  it.each([66, 300, 1000])('a manual spline of %i knots, far longer than a link, reads back whole', (n) => {
    const work = longSpline(n);
    const text = linkFor(work);
    expect(fitsInLink(text), 'longer than a link').toBe(false);
    expect(parseLink(text).ok, 'a link of it is refused').toBe(false);
    const r = readSave(text);
    expect(r.kind).toBe('ok');
    expect(r.kind === 'ok' && sameWork(r.value.scene, work.scene)).toBe(true);
  });
  it('a renderer=2d in saved work is dropped: only a link chooses the renderer', () => {
    const r = readSave('p0=0,0&p1=1,1&dp0=1,0&dp1=1,0&t=0.5&renderer=2d');
    expect(r.kind).toBe('ok');
    expect(r.kind === 'ok' && 'renderer' in r.value).toBe(false);
    expect(r.kind === 'ok' && r.value.scene.spline.knots.length).toBe(2);
  });
  it('a scene in another basis (basis=…&g=…) reads back, and stays in the earlier-work stack', () => {
    const bezier = link('basis=bezier&g=0,0;1,1;2,1;3,0');
    const text = linkFor(bezier);
    const r = readSave(text);
    expect(r.kind).toBe('ok');
    expect(r.kind === 'ok' && r.value.scene.basis.id).toBe('bezier');
    expect(r.kind === 'ok' && sameWork(r.value.scene, bezier.scene)).toBe(true);
    const kept = earlierFrom(earlierText([A, bezier, longSpline(300)]));
    expect(kept.map((k) => k.scene.basis.id)).toEqual(['hermite', 'bezier', 'hermite']);
    expect(kept[2]?.scene.spline.knots.length).toBe(300);
  });
  it('a text over the storage limit is unreadable with a sentence, not a crash', () => {
    const r = readSave(`knots=${'0,0;'.repeat(MAX_SAVED_LENGTH / 4)}1,1`);
    expect(r.kind).toBe('unreadable');
    expect(r.kind === 'unreadable' && r.reason).toMatch(/characters long; at most 1 000 000/);
  });
});

describe('readSave', () => {
  it('reads what the app writes', () => {
    const r = readSave(linkFor(A));
    expect(r.kind).toBe('ok');
  });
  it('reads a saved spline (knots, no p0 … dp1) back to the same spline', () => {
    const spline = parseLink('#knots=0,0;1,1;2,0&rule=natural&u=1.5');
    if (!spline.ok) throw new Error('link');
    const r = readSave(linkFor(spline.value));
    expect(r.kind).toBe('ok');
    expect(r.kind === 'ok' && r.value.scene).toEqual(spline.value.scene);
  });
  it('nothing stored is none; text that is not a whole scene is unreadable, never "the default scene"', () => {
    expect(readSave(null)).toEqual({ kind: 'none' });
    for (const bad of ['garbage', '', '{"p0":[1,2]}', 'step=3', `${linkFor(A)}`.replace('p0=-1,-1', 'p0=x,1')])
      expect(readSave(bad).kind).toBe('unreadable');
    const r = readSave('garbage');
    if (r.kind === 'unreadable') expect(r.reason).toContain('garbage');
  });
});

describe('displace (earlier work, a small stack)', () => {
  it('a link over work keeps the work; over the same curve it displaces nothing', () => {
    expect(displace([], null, A, B)?.kept).toEqual([A]);
    expect(displace([], null, A, { ...A, step: 3 })).toBeNull(); // a reload of the own address
  });
  it('link C after an unanswered link B keeps A, not B (a) — on a fresh load or a hashchange alike', () => {
    const afterB = displace([], null, A, B);
    const afterC = afterB && displace(afterB.kept, afterB.opened, B, C);
    expect(afterC?.kept).toEqual([A]);
    expect(afterC?.opened).toEqual(C);
  });
  it('an edited link scene is work: it is kept too, on top', () => {
    const afterB = displace([], null, A, B);
    const afterC = afterB && displace(afterB.kept, afterB.opened, B2, C);
    expect(afterC?.kept.map(p0)).toEqual([p0(A), p0(B2)]);
  });
  it('the untouched default scene and "no work" keep nothing; duplicates are kept once; the stack is bounded', () => {
    const d = { scene: defaultScene(), step: 0, projector: false, exercise: null };
    expect(displace([], null, d, B)?.kept).toEqual([]);
    expect(displace([], null, null, B)?.kept).toEqual([]);
    expect(displace([A], null, A, B)?.kept).toEqual([A]);
    let kept: readonly LinkState[] = [];
    for (let i = 0; i < EARLIER_LIMIT + 3; i++) {
      const work = link(`p0=${i},0&p1=1,0&dp0=0,1&dp1=0,1`);
      kept = displace(kept, null, work, C)?.kept ?? kept;
    }
    expect(kept.length).toBe(EARLIER_LIMIT);
    expect(p0(kept[kept.length - 1])).toEqual([EARLIER_LIMIT + 2, 0]);
  });
  it('round-trips through storage text; unreadable lines are dropped', () => {
    expect(earlierFrom(earlierText([A, B2]))).toEqual([A, B2]);
    expect(earlierFrom(`garbage\n${linkFor(A)}`)).toEqual([A]);
    expect(earlierFrom(null)).toEqual([]);
  });
});

describe('two tabs: otherTabsSave and keepWork', () => {
  const text = (l: LinkState) => linkFor(l);
  it('a different save of other work is another tab’s; this tab’s own text, or the same work, is not', () => {
    expect(otherTabsSave(text(A), text(A), A), 'what this tab wrote').toBeNull();
    expect(otherTabsSave(null, null, A), 'nothing written by anyone').toBeNull();
    expect(otherTabsSave(text(A), text({ ...A, step: 3 }), A), 'the same curve, another step').toBeNull();
    expect(p0(otherTabsSave(text(A), text(B), A)?.theirs ?? undefined)).toEqual(p0(B));
    expect(otherTabsSave(null, text(B), A)?.theirs, 'a tab that wrote nothing yet').toBeDefined();
    expect(otherTabsSave(text(A), null, A), 'removed: this tab’s work is no longer saved').toEqual({ theirs: null });
  });

  it('keepWork puts work on top once, keeps nothing that is not work, and can be applied again', () => {
    const once = keepWork([B], null, A);
    expect(once.map(p0)).toEqual([p0(B), p0(A)]);
    expect(keepWork(once, null, A).map(p0), 'applied again: the same stack').toEqual(once.map(p0));
    const kept = [B];
    expect(keepWork(kept, null, link('')), 'the default scene').toBe(kept);
    expect(keepWork(kept, C, C), 'the unedited last link').toBe(kept);
    expect(keepWork(kept, null, null)).toBe(kept);
  });

  it('A edits, B edits, A edits again: both tabs’ work stays reachable', () => {
    // B saves b over a (B keeps a); A is told (A keeps its a); A saves a2 over b (A keeps b)
    const a = A;
    const b = B;
    const a2 = B2;
    let stack: readonly LinkState[] = [];
    const byB = otherTabsSave(null, text(a), b);
    if (byB?.theirs) stack = keepWork(stack, null, byB.theirs);
    if (otherTabsSave(text(a), text(b), a)) stack = keepWork(stack, null, a);
    const byA = otherTabsSave(text(a), text(b), a2);
    if (byA?.theirs) stack = keepWork(stack, null, byA.theirs);
    expect(stack.map(p0)).toEqual([p0(a), p0(b)]);
  });
});

describe('restoreTop', () => {
  it('brings back the most recent; an unedited link scene on screen is not kept', () => {
    const r = restoreTop([A], C, C);
    expect(r?.restored).toEqual(A);
    expect(r?.kept).toEqual([]);
    expect(restoreTop([], C, C)).toBeNull();
  });
  it('work on screen goes to the bottom, so Restore again walks through everything and loses nothing', () => {
    const first = restoreTop([A, B2], C, C);
    expect(first?.restored).toEqual(B2);
    const second = first && restoreTop(first.kept, C, first.restored);
    expect(second?.restored).toEqual(A);
    expect(second?.kept.map(p0)).toEqual([p0(B2)]);
  });
});

describe('recoverySlot', () => {
  it('copies to the first free key, reuses the key already holding the same text, never overwrites', () => {
    const store = new Map<string, string>();
    const holds = (k: string) => store.get(k) ?? null;
    expect(recoverySlot('garbage', holds)).toEqual({ key: RECOVERY_KEY, write: true });
    store.set(RECOVERY_KEY, 'garbage');
    expect(recoverySlot('garbage', holds)).toEqual({ key: RECOVERY_KEY, write: false });
    expect(recoverySlot('other', holds)).toEqual({ key: `${RECOVERY_KEY}-2`, write: true });
    for (let i = 2; i <= RECOVERY_SLOTS; i++) store.set(`${RECOVERY_KEY}-${i}`, `x${i}`);
    expect(recoverySlot('other', holds)).toBeNull();
  });
});

describe('the shader exercise’s earlier texts', () => {
  it('reads back what is written; keeps work once, on top; the starter and blanks are not work', () => {
    const once = keepText([], 'return a;', 'starter');
    expect(once).toEqual(['return a;']);
    expect(keepText(once, 'return a;', 'starter'), 'applied again').toBe(once);
    expect(keepText(once, 'starter', 'starter')).toBe(once);
    expect(keepText(once, '  \n', 'starter')).toBe(once);
    const two = keepText(once, 'return b;', 'starter');
    expect(keepText(two, 'return a;', 'starter')).toEqual(['return b;', 'return a;']);
    expect(earlierTexts(JSON.stringify(two))).toEqual(two);
    expect(earlierTexts('not json')).toEqual([]);
    expect(earlierTexts('{"a":1}')).toEqual([]);
    expect(earlierTexts(null)).toEqual([]);
  });
});

describe('the autosave carries every lesson’s scene', () => {
  const tension = stepNumber('tension') ?? 0;
  const wave = stepOwnScene(tension);
  if (!wave) throw new Error('tension has its own curve');
  const work: LinkState = {
    ...A,
    step: 3,
    lessons: { splines: { scene: wave, step: tension }, bases: { scene: B.scene, step: 15 } },
  };

  it('reads back what it writes: the scene on screen and each kept lesson’s scene and step', () => {
    const r = readSave(saveText(work));
    if (r.kind !== 'ok') throw new Error(r.kind);
    expect(p0(r.value)).toEqual(p0(A));
    expect(r.value.step).toBe(3);
    expect(r.value.lessons?.splines?.step).toBe(tension);
    expect(r.value.lessons?.splines?.scene.spline).toEqual(wave.spline);
    expect(sceneSegment(r.value.lessons?.bases?.scene ?? defaultScene()).p0).toEqual(sceneSegment(B.scene).p0);
  });

  it('the scene on screen is the link (readers that ignore the kept lessons read the same work); an older autosave reads as before', () => {
    const text = saveText(work);
    expect(text.startsWith(`${linkFor({ ...work, lessons: undefined })}&kept-`)).toBe(true);
    const parsed = parseLink(text, MAX_SAVED_LENGTH);
    expect(parsed.ok && p0(parsed.value)).toEqual(p0(A));
    const old = readSave(linkFor(A));
    expect(old.kind === 'ok' && old.value.lessons).toBeUndefined();
  });

  it('an unreadable kept lesson is dropped, the work on screen still read', () => {
    const r = readSave(`${linkFor(A)}&kept-splines=knots%3Dgarbage&kept-nope=p0%3D1,1`);
    expect(r.kind === 'ok' && r.value.lessons).toEqual({});
  });
});
