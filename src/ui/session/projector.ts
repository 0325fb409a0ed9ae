/** Projector mode's page style: large maths, thick curves (style.css `body.projector`). */

/** Show the page in projector style or not: sessionBar.ts as the state changes, boot.ts at the first frame. */
export function showProjector(doc: Document, on: boolean): void {
  doc.body.classList.toggle('projector', on);
}
