/**
 * A step's equations, whichever lesson it belongs to, by step number: the step record's own TeX
 * and speech (lessonStep.ts) in the lecture's Hermite matrix, with slot ids unique to the step.
 */
import { HERMITE_MATRIX } from '../../math/hermite';
import { lessonOf, stepAt } from './lecture';
import type { LectureTex } from './lectureTex';
import type { Speech } from './speechWords';

/** The TeX of step n (0 … LAST_STEP; 0 is the Explore matrix form). */
export const lessonStepTex = (n: number): LectureTex => stepAt(n).tex(HERMITE_MATRIX, `${lessonOf(n).slotPrefix}${n}`);

/** The spoken equations of step n, parallel to lessonStepTex(n). */
export const lessonStepSpeech = (n: number): Speech => stepAt(n).speech(HERMITE_MATRIX);
