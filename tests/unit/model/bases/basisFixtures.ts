/** The bases the basis tests share: every registered one, a typed M and a cardinal spline. */
import { ratOf } from '../../../../src/math/rational';
import {
  type BasisChoice,
  cardinalChoice,
  customChoice,
  REGISTERED_CHOICES,
} from '../../../../src/model/bases/basisChoice';
import type { LectureTex, SlotValue } from '../../../../src/model/lessons/lectureTex';
import { quantityKey, type Speech, speakLine } from '../../../../src/model/lessons/speechWords';
import { defaultScene, type Scene } from '../../../../src/model/state/scene';
import { withBasis } from '../../../../src/model/state/sceneBasis';
import { initialState } from '../../../../src/model/state/store';

/** A registered basis by its id. */
export const choice = (id: string): BasisChoice => {
  const c = REGISTERED_CHOICES.find((b) => b.id === id);
  if (!c) throw new Error(id);
  return c;
};

/** The default scene's curve, kept, in basis `b`. */
export const inBasis = (b: BasisChoice): Scene => {
  const r = withBasis(defaultScene(), b, 'curve');
  if (!r.ok) throw new Error(r.errors.join(' '));
  return r.value;
};

/** The numbers a TeX shows, as quantity keys. */
export const texQuantities = (tex: LectureTex) =>
  new Set(tex.slots.filter((s) => s.digits >= 0).map((s) => quantityKey(s.value, s.digits)));

/** A speech read out for `scene` (fixed slots as −0.5). */
export const spoken = (speech: Speech, scene: Scene) => {
  const state = initialState(scene);
  const valueAt = (v: SlotValue) => (v.kind === 'live' ? v.read(state) : -0.5);
  return speech.lines.map((l) => speakLine(l, valueAt)).join('. ');
};

/** The Hermite matrix typed in by hand (a custom basis equal to a registered one). */
export const typed = (() => {
  const r = customChoice(
    [2, -2, 1, 1, -3, 3, -2, -1, 0, 0, 1, 0, 1, 0, 0, 1].map((n) => ratOf(n) ?? { num: 0n, den: 1n }),
  );
  if (!r.ok) throw new Error(r.errors.join(' '));
  return r.value;
})();

/** The cardinal spline of tension ⅓. */
export const cardinal = (() => {
  const r = cardinalChoice(ratOf(1, 3) ?? { num: 0n, den: 1n });
  if (!r.ok) throw new Error(r.errors.join(' '));
  return r.value;
})();

/** Every basis the panels can show. */
export const ALL: BasisChoice[] = [...REGISTERED_CHOICES, typed, cardinal];
