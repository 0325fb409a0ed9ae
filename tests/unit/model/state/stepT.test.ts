/**
 * A step with its own t and view (LectureStep.t, .view: the basis functions step, 8): it opens at
 * t = 0.6 in the lecture's view however it is reached — clicker, link by number or by id, the
 * embed API's setStep — and every time; leaving it for another step gives back the t and view the
 * lesson had; Explore keeps what is on screen; a link that gives t keeps it (round trip).
 */
import { describe, expect, it } from 'vitest';
import { linkFor, parseLink } from '../../../../src/model/io/link';
import { stepAt, stepNumber } from '../../../../src/model/lessons/lecture';
import type { Intent } from '../../../../src/model/state/intents';
import { defaultScene, WORLD_FRAME } from '../../../../src/model/state/scene';
import { createStore, initialState } from '../../../../src/model/state/store';

const basis = stepNumber('basis-functions') ?? -1;
const zoomed = { xMin: -1, xMax: 0.5, yMin: -0.6, yMax: 0.4 };

function lectureAt(step: number, u: number) {
  const store = createStore(initialState(defaultScene()));
  const go = (intent: Intent) => store.dispatch(intent);
  go({ type: 'setStep', step });
  go({ type: 'setU', u });
  go({ type: 'setFrame', frame: zoomed });
  return { store, go };
}

describe('the basis functions step opens at its own t and view', () => {
  it('is step 8 and asks for t = 0.6 in the lecture’s view', () => {
    expect(basis).toBe(8);
    expect(stepAt(basis).t).toBe(0.6);
    expect(stepAt(basis).view).toEqual(WORLD_FRAME);
  });

  it('by the clicker, every time; going back gives step 7 the t and view it was left with', () => {
    const { store, go } = lectureAt(7, 0.25);
    go({ type: 'setStep', step: 8 });
    expect(store.state.scene.u).toBe(0.6);
    expect(store.state.frame).toEqual(WORLD_FRAME);
    go({ type: 'setU', u: 0.45 }); // the lecturer scrubs in step 8
    go({ type: 'setStep', step: 7 });
    expect(store.state.scene.u).toBe(0.25);
    expect(store.state.frame).toEqual(zoomed);
    go({ type: 'setStep', step: 8 }); // back again: the slide as prepared, not the scrubbed 0.45
    expect(store.state.scene.u).toBe(0.6);
  });

  it('on to the next lesson and back: the lecture keeps the user’s t for its other steps', () => {
    const { store, go } = lectureAt(7, 0.2);
    go({ type: 'setStep', step: 8 });
    go({ type: 'setStep', step: 9 }); // Next: Splines
    expect(store.state.step).toBe(9);
    go({ type: 'setStep', step: 8 }); // Previous
    expect(store.state.scene.u).toBe(0.6);
    go({ type: 'setStep', step: 3 }); // a jump (menu, embed API)
    expect(store.state.scene.u).toBe(0.2);
  });

  it('Explore keeps what is on screen, as it always has', () => {
    const { store, go } = lectureAt(7, 0.2);
    go({ type: 'setStep', step: 8 });
    go({ type: 'setStep', step: 0 });
    expect(store.state.scene.u).toBe(0.6);
    expect(store.state.beforeStepT).toBeNull();
  });

  it('by its link, numbered or by id, without t: 0.6; with t: the link’s; the link written there round-trips t', () => {
    for (const hash of ['#step=8', '#step=basis-functions', '#p0=-1.5,-0.2&step=basis-functions']) {
      const r = parseLink(hash);
      expect(r.ok && r.value.scene.u, hash).toBe(0.6);
    }
    const given = parseLink('#t=0.35&step=8');
    expect(given.ok && given.value.scene.u).toBe(0.35);
    expect(parseLink('#step=7').ok && (parseLink('#step=7') as { value: { scene: { u: number } } }).value.scene.u).toBe(
      0.3,
    );
    const { store, go } = lectureAt(7, 0.2);
    go({ type: 'setStep', step: 8 });
    go({ type: 'setU', u: 0.45 });
    const link = linkFor({ scene: store.state.scene, step: store.state.step, projector: false, exercise: null });
    expect(link).toContain('t=0.45');
    const back = parseLink(`#${link}`);
    expect(back.ok && [back.value.step, back.value.scene.u]).toEqual([8, 0.45]);
  });

  it('a link loaded into step 8 opens in its view (and a zoomed view elsewhere stays)', () => {
    const { store, go } = lectureAt(7, 0.2);
    const r = parseLink('#step=8');
    if (!r.ok) throw new Error('link');
    go({ type: 'load', scene: r.value.scene, step: r.value.step, projector: false, exercise: null });
    expect(store.state.frame).toEqual(WORLD_FRAME);
    expect(store.state.scene.u).toBe(0.6);
    const seven = parseLink('#step=7');
    if (!seven.ok) throw new Error('link');
    go({ type: 'setFrame', frame: zoomed });
    go({ type: 'load', scene: seven.value.scene, step: seven.value.step, projector: false, exercise: null });
    expect(store.state.frame).toEqual(zoomed);
  });
});
