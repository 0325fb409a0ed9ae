/**
 * When a spoken twin may be rewritten, as speechPanel.ts decides for the TeX panels' twins: when
 * a drag or nudge burst ends (state.active back to null), when it is first asked, and otherwise
 * at most every SPEECH_THROTTLE_MS while t is scrubbed or played, with a trailing write so the
 * last value lands. The trailing write comes in a frame of its own (`wake` asks for one), with
 * that frame's state, never from the timer.
 *
 * Allocation convention: nothing per call but the timer when a write is held back.
 */
import type { AppState } from '../../model/state/intents';
import { createMemo } from './memo';
import { SPEECH_THROTTLE_MS } from './speechPanel';

/** A throttle for one group of spoken texts. */
export interface SpeechThrottle {
  /** Whether the texts should be written for `state` now (then it counts as written). */
  due(state: AppState): boolean;
  /** Forget what was written (hidden: the next question writes at once). */
  forget(): void;
}

/** A throttle; `wake` asks for the frame a held-back write falls due in. */
export function createSpeechThrottle(wake: () => void): SpeechThrottle {
  const written = createMemo<[AppState['scene']]>();
  let lastWrite = Number.NEGATIVE_INFINITY;
  let held = false;
  const fire = () => {
    held = false;
    wake();
  };
  return {
    due(state) {
      if (!written.differs(state.scene)) return false;
      if (state.active !== null) return false; // mid-drag: the release writes
      const now = performance.now();
      const wait = lastWrite + SPEECH_THROTTLE_MS - now;
      if (wait <= 0 || written.last(0) === undefined) {
        written.remember(state.scene);
        lastWrite = now;
        return true;
      }
      if (!held) {
        held = true;
        setTimeout(fire, wait);
      }
      return false;
    },
    forget() {
      written.forget();
    },
  };
}
