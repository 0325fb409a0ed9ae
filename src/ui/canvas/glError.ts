/**
 * What a student sees when the curve cannot be drawn because a shader failed to compile or link
 * (or the GL renderer could not be built): one plain sentence, with the compiler's log (source
 * line numbers included, see gl/program.ts) folded away in a <details> for whoever maintains the
 * app. DOM APIs and textContent only: the log is driver text and never parsed as HTML.
 */

/** The sentence shown above the folded log. */
export const GL_FAILURE_SENTENCE =
  'The curve cannot be drawn here: this browser’s graphics driver refused Hermite Lab’s drawing program. ' +
  'The panels and numbers still work; reloading the page or another browser may help.';

/** The folded part's label. */
export const GL_FAILURE_SUMMARY = 'Details for whoever looks after Hermite Lab';

/** The compiler log of `error` folded in a closed <details> (also under the Canvas 2D fallback's note). */
export function foldedLog(doc: Document, error: unknown): HTMLDetailsElement {
  const details = doc.createElement('details');
  const summary = doc.createElement('summary');
  summary.textContent = GL_FAILURE_SUMMARY;
  const log = doc.createElement('pre');
  log.className = 'stage__error-log';
  log.textContent = error instanceof Error ? error.message : String(error);
  details.append(summary, log);
  return details;
}

/**
 * Show `error` (what createProgram or a renderer threw) in the #gl-error box and unhide it: only
 * when nothing can draw at all (normally the Canvas 2D fallback takes over, see stage.ts).
 */
export function showGlFailure(box: HTMLElement, error: unknown): void {
  const sentence = box.ownerDocument.createElement('p');
  sentence.textContent = GL_FAILURE_SENTENCE;
  box.replaceChildren(sentence, foldedLog(box.ownerDocument, error));
  box.hidden = false;
}
