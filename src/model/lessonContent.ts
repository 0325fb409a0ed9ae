/**
 * A step's equations, whichever lesson it belongs to: the seed lecture's (lectureTex.ts,
 * lectureSpeech.ts) or the splines lesson's (splineLesson.ts). The UI asks here, by step number.
 */
import { HERMITE_MATRIX } from '../math/hermite';
import { LECTURE_LENGTH } from './lecture';
import { stepSpeech } from './lectureSpeech';
import { type LectureTex, stepTex } from './lectureTex';
import type { Speech } from './speechWords';
import { splineStep } from './splineLesson';

/** The TeX of step n (1 … LAST_STEP). */
export const lessonStepTex = (n: number): LectureTex =>
  n > LECTURE_LENGTH ? splineStep(n).tex : stepTex(n, HERMITE_MATRIX);

/** The spoken equations of step n, parallel to lessonStepTex(n). */
export const lessonStepSpeech = (n: number): Speech =>
  n > LECTURE_LENGTH ? splineStep(n).speech : stepSpeech(n, HERMITE_MATRIX);
