/**
 * The spoken twin of a TeX panel: its equations as sentences (lectureSpeech.ts) in a screen
 * reader's reading order, one paragraph per sentence, with the very numbers the TeX shows.
 *
 * The text is current when it is read, but is not rewritten on every drag frame: a screen reader
 * that tracks changes in its buffer would chatter, and building strings per frame costs. It is
 * written when a drag or nudge burst ends (state.active back to null), when it is first shown,
 * and otherwise at most every SPEECH_THROTTLE_MS (the t slider, Play), with a trailing write so
 * the last value always lands. It is never a live region; "Read the equation" announces it on
 * request (see lecturePanel.ts).
 */
import { type Speech, speakLine } from '../../model/lessons/speechWords';
import type { AppState } from '../../model/state/intents';
import { patchText } from './dom';
import { createMemo } from './memo';
import { slotNumber } from './texPanel';

/** Least time between two rewrites of a settled panel's text, ms. */
export const SPEECH_THROTTLE_MS = 500;

/** A panel's equations as readable text. */
export interface SpeechPanel {
  readonly element: HTMLElement;
  /** Called every frame; costs a comparison unless the text is due. */
  update(state: AppState): void;
  /** The text for `state`, written out first if it is behind (a request to hear it). */
  text(state: AppState): string;
}

/**
 * Build the readable text of `speech` into `host` (one paragraph per sentence). `invalidate`
 * asks for a frame when a throttled write falls due, so every write happens in a frame, with the
 * state of that frame (never a stale one from a timer).
 */
export function createSpeechPanel(host: HTMLElement, speech: Speech, invalidate: () => void): SpeechPanel {
  const doc = host.ownerDocument;
  const paragraphs = speech.lines.map(() => host.appendChild(doc.createElement('p')));
  // The scene and selected knot the text was written for (a throttled update may not write yet).
  const written = createMemo<[AppState['scene'], number]>();
  let lastWrite = Number.NEGATIVE_INFINITY;
  let due = false; // a throttled write has a frame coming

  const write = (state: AppState) => {
    written.remember(state.scene, state.selectedKnot);
    lastWrite = performance.now();
    const valueAt = (v: Parameters<typeof slotNumber>[0]) => slotNumber(v, state);
    speech.lines.forEach((line, i) => {
      const p = paragraphs[i];
      if (p) patchText(p, `${speakLine(line, valueAt)}.`);
    });
  };
  const wake = () => {
    due = false;
    invalidate();
  };

  return {
    element: host,
    update(state) {
      if (!written.differs(state.scene, state.selectedKnot)) return;
      if (state.active !== null) return; // mid-drag or nudge burst: the release writes
      const wait = lastWrite + SPEECH_THROTTLE_MS - performance.now();
      if (wait <= 0) write(state);
      else if (!due) {
        due = true; // the last value of a scrub still lands
        setTimeout(wake, wait);
      }
    },
    text(state) {
      if (written.differs(state.scene, state.selectedKnot)) write(state);
      return paragraphs.map((p) => p.textContent ?? '').join(' ');
    },
  };
}
