/**
 * The lessons' table of maths typeset at build time (virtual:tex-table-lessons, scripts/texTable.ts):
 * a chunk of its own, because Explore, the opening page, shows none of it (docs/performance.md,
 * "Maths typeset at build time"). Explore never asks for it unprompted; it is fetched ahead of
 * the steps that need it: with the rest of the app when the page opens on a step (main.ts), when
 * a step shows or the pointer reaches "Start the lecture" (lecturePanel.ts: the first step's
 * maths is in Explore's table, so the clicker's first press needs no fetch), when the Export menu
 * opens (printView.ts: Print all steps), and when a panel needs maths it holds (texPanel.ts, which
 * waits for it rather than load KaTeX). Small on purpose: main.ts imports it, so it is in the
 * page's first chunk.
 */
import { lazyModule } from './lazy';

/** The lessons' table, `{ texKey: html }`, loaded at most once per page. */
export const lessonTexTable = lazyModule(() => import('virtual:tex-table-lessons').then((m) => m.default));

/** Start fetching the lessons' table (once); a failure is left to the panel that needs it. */
export const prefetchLessonTex = (): void => {
  lessonTexTable.load().catch(() => {});
};
