/**
 * Limits shared by the scene and the number readers (a leaf module, so number.ts and scene.ts do
 * not import each other).
 */

/** Largest coordinate magnitude the app accepts anywhere (typed, dragged, linked). */
export const COORD_LIMIT = 1e6;
