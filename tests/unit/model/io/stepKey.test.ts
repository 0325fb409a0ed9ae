/**
 * Links name a step by its stable id (`step=matrix-form`), and every numbered form the app wrote
 * before ids keeps opening the step it opened then: the numbers go through a frozen table, so
 * inserting a record in a lesson's list moves no link.
 */
import { describe, expect, it } from 'vitest';
import { HERMITE_MATRIX } from '../../../../src/math/hermite';
import { readMessage } from '../../../../src/model/io/embedMessage';
import { linkFor, parseLink } from '../../../../src/model/io/link';
import { NUMBERED_STEPS, STEP_ID, stepKeyFor, stepOfKey } from '../../../../src/model/io/stepKey';
import { BASES_STEPS } from '../../../../src/model/lessons/basesSteps';
import { EXPLORE_STEP, HERMITE_STEPS } from '../../../../src/model/lessons/hermiteSteps';
import { COURSE, courseOf, LAST_STEP, STEPS, stepAt } from '../../../../src/model/lessons/lecture';
import type { LectureStep, LessonSpec } from '../../../../src/model/lessons/lessonStep';
import { SPLINE_STEPS } from '../../../../src/model/lessons/splineSteps';
import { defaultScene } from '../../../../src/model/state/scene';

/** Every numbered link form the app wrote or read before steps had ids: what it opened then. */
const OLD_LINKS: readonly [hash: string, step: number, title: string][] = [
  ['#step=0', 0, 'Explore'],
  ['#step=1', 1, 'Linear interpolation'],
  ['#step=2', 2, 'Hermite interpolation'],
  ['#step=3', 3, 'Coordinate functions'],
  ['#step=4', 4, 'A cubic is needed'],
  ['#step=5', 5, 'Solve for A, B, C, D'],
  ['#step=6', 6, 'Polynomial in the points'],
  ['#step=7', 7, 'Matrix form'],
  ['#step=8', 8, 'Basis functions'],
  ['#step=007', 7, 'Matrix form'],
  ['#lesson=hermite&step=2', 2, 'Hermite interpolation'],
  ['#lesson=hermite', 0, 'Explore'],
  ['#lesson=splines', 9, 'Joining two segments'],
  ['#lesson=splines&step=1', 9, 'Joining two segments'],
  ['#lesson=splines&step=2', 10, 'C0, G1, C1'],
  ['#lesson=splines&step=3', 11, 'Catmull-Rom: tangents from the neighbours'],
  ['#lesson=splines&step=4', 12, 'Cardinal splines: tension'],
  ['#lesson=splines&step=5', 15, 'Centripetal: no cusps, no loops'], // after the inserted 13 and 14, the speed and cusp steps
  ['#lesson=bases', 16, 'One cubic, many bases'],
  ['#lesson=bases&step=1', 16, 'One cubic, many bases'],
  ['#lesson=bases&step=2', 17, 'Bézier: why p0 + p′0/3'],
  ['#lesson=bases&step=3', 19, 'B-spline: near, not through'], // after the inserted 18, 'Bézier as repeated lerp'
  ['#lesson=bases&step=4', 20, 'Catmull-Rom: through the middle two'],
  ['#lesson=bases&step=5', 21, 'Type your own matrix'],
  ['#lesson=bases&step=6', 22, 'The vertex shader'],
];

const stepOf = (hash: string): number | string => {
  const r = parseLink(hash);
  return r.ok ? r.value.step : r.errors.join(' ');
};

const LESSON_SPECS: readonly LessonSpec[] = COURSE.lessons;

/** A made-up step to insert. */
const extra = (id: string): LectureStep => ({ ...EXPLORE_STEP, id, title: `Inserted ${id}` });

describe('step ids', () => {
  it('are unique, look like words (never numbers) and cover the frozen table', () => {
    const ids = STEPS.map((s) => s.id);
    expect(new Set(ids).size).toBe(ids.length);
    for (const id of ids) expect(id, id).toMatch(STEP_ID);
    for (const table of Object.values(NUMBERED_STEPS))
      for (const id of table) expect(COURSE.numbers.has(id), id).toBe(true);
    expect(STEPS).toEqual([EXPLORE_STEP, ...HERMITE_STEPS, ...SPLINE_STEPS, ...BASES_STEPS]);
  });

  it('the writer writes step=<id> (none for Explore) and reads every step back', () => {
    for (let n = 0; n <= LAST_STEP; n++) {
      const hash = linkFor({ scene: defaultScene(), step: n, projector: false, exercise: null });
      const id = stepAt(n).id;
      if (n === 0) expect(hash).not.toContain('step=');
      else expect(hash.split('&')).toContain(`step=${id}`);
      expect(hash).not.toContain('lesson=');
      expect(stepOf(`#${hash}`), id).toBe(n);
      expect(stepOf(`#step=${id}`), id).toBe(n);
    }
    expect(stepOf('#step=matrix-form')).toBe(7);
    expect(stepOf('#lesson=splines&step=tension')).toBe(12);
  });
});

describe('old numbered links', () => {
  it('every one opens the same step as before', () => {
    for (const [hash, n, title] of OLD_LINKS) {
      expect(stepOf(hash), hash).toBe(n);
      expect(stepAt(n).title, hash).toBe(title);
    }
  });

  it('and old embed messages too', () => {
    for (let n = 0; n <= 8; n++)
      expect(readMessage({ hermiteLab: 1, type: 'setStep', step: n })).toEqual({
        kind: 'request',
        request: { type: 'setStep', id: null, step: n },
      });
    expect(readMessage({ hermiteLab: 1, type: 'setStep', step: 'tension' })).toMatchObject({
      request: { step: 12 },
    });
    expect(readMessage({ hermiteLab: 1, type: 'setStep', step: 'nope' })).toEqual({ kind: 'ignore' });
  });

  it('refuses what never named a step, with a sentence naming the key', () => {
    expect(stepOf('#step=9')).toBe('step: 9 is outside 0 … 8.');
    expect(stepOf('#lesson=splines&step=6')).toBe('step: 6 is outside 1 … 5 (the splines lesson has 5 steps).');
    expect(stepOf('#lesson=bases&step=0')).toBe('step: 0 is outside 1 … 6 (the other bases lesson has 6 steps).');
    expect(stepOf('#step=eight')).toMatch(/^step: “eight” is not a whole number from 0 to 8 .*name of a step/);
    expect(stepOf('#lesson=hermite&step=tension')).toBe(
      'step: tension is a step of the splines lesson, not of the hermite curves lesson.',
    );
  });
});

describe('inserting a step', () => {
  // A record at the front of every lesson, and one in the middle of the seed lecture.
  const inserted = courseOf(
    EXPLORE_STEP,
    LESSON_SPECS.map((l) => {
      const steps = [extra(`new-${l.id}`), ...l.steps];
      if (l.id === 'hermite') steps.splice(4, 0, extra('new-middle'));
      return { ...l, steps };
    }),
  );
  const idAt = (n: number | undefined) => (n === undefined ? undefined : inserted.steps[n]?.id);

  it('moves the numbers but not what an id link opens', () => {
    for (let n = 1; n <= LAST_STEP; n++) {
      const id = stepAt(n).id;
      const r = stepOfKey(inserted, undefined, { kind: 'id', id });
      expect(r.ok && idAt(r.value), id).toBe(id);
      expect(r.ok && r.value, id).not.toBe(n); // the step did move
      expect(r.ok && stepKeyFor(inserted, r.value), id).toBe(id); // and is written by its id
    }
  });

  it('and old numbered links still open their step', () => {
    for (const [lesson, table] of Object.entries(NUMBERED_STEPS) as [keyof typeof NUMBERED_STEPS, string[]][])
      for (const [k, id] of table.entries()) {
        const n = lesson === 'hermite' ? k : k + 1;
        const r = stepOfKey(inserted, lesson, { kind: 'number', n });
        expect(r.ok && idAt(r.value), `${lesson} ${n}`).toBe(id);
      }
  });

  it('the inserted course still builds every step’s equations', () => {
    expect(inserted.steps.length).toBe(STEPS.length + 4);
    for (const s of inserted.steps) expect(s.tex(HERMITE_MATRIX, 'x').tex.length).toBeGreaterThan(0);
  });
});
