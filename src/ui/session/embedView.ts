/**
 * The embedded view (`embed=1`): the canvas and only the chosen panels, no header, session bar,
 * title card, tools or toolbars, laid out by style.css (`body.embed`) to fill the iframe. While an
 * exercise is open, its instructions, Check and verdict stay (the rest of the tools go).
 */
import type { PanelId } from '../../model/lessons/lecture';

/** Switch the document to the embedded view showing `panels`; the result follows the open exercise. */
export function showEmbedView(doc: Document, panels: readonly PanelId[]): (exercise: boolean) => void {
  const body = doc.body;
  body.classList.add('embed');
  let side = false;
  let plots = false;
  for (const el of doc.querySelectorAll<HTMLElement>('[data-panel]')) {
    const shown = panels.some((p) => p === el.dataset.panel);
    el.classList.toggle('is-embedded', shown);
    if (shown && el.closest('.plots')) plots = true;
    else if (shown) side = true;
  }
  body.classList.toggle('embed--no-plots', !plots);
  const exercise = (open: boolean) => {
    body.classList.toggle('embed--exercise', open);
    body.classList.toggle('embed--no-side', !side && !open);
  };
  exercise(false);
  return exercise;
}
