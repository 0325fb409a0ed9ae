/**
 * A step's equations, whichever lesson it belongs to: the seed lecture's (lectureTex.ts,
 * lectureSpeech.ts, in the lecture's Hermite matrix), the splines lesson's (splineLesson.ts) or
 * the bases lesson's (basesLesson.ts). The UI asks here, by step number.
 */
import { HERMITE_MATRIX } from '../../math/hermite';
import { basesStep } from './basesLesson';
import { lessonOf } from './lecture';
import { stepSpeech } from './lectureSpeech';
import { type LectureTex, stepTex } from './lectureTex';
import type { Speech } from './speechWords';
import { splineStep } from './splineLesson';

const content = (n: number): { tex: LectureTex; speech: Speech } => {
  const lesson = lessonOf(n).id;
  if (lesson === 'splines') return splineStep(n);
  if (lesson === 'bases') return basesStep(n);
  return { tex: stepTex(n, HERMITE_MATRIX), speech: stepSpeech(n, HERMITE_MATRIX) };
};

/** The TeX of step n (1 … LAST_STEP). */
export const lessonStepTex = (n: number): LectureTex => content(n).tex;

/** The spoken equations of step n, parallel to lessonStepTex(n). */
export const lessonStepSpeech = (n: number): Speech => content(n).speech;
