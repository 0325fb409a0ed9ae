/**
 * Projector mode, lecture step: the side column may not scroll, so the code box of the shader panel
 * takes the height the column leaves (never below two lines) — growing back into room an earlier
 * layout took (a step's maths, a shorter window) as well as shrinking — and scrolls so the lines
 * where main() builds [t³ t² t 1] and reads u_basis end at its bottom, with as many of the lines
 * before them (the segment's geometry, t) as fit above, the first of them whole. It is the last to adjust: the step's maths
 * has already fitted itself (lecturePanel) when this runs. Measures layout only when the step, the
 * mode or a size changed, never per frame.
 */

/** Keep `code` (a scrolling box inside `column`) small enough for the column not to scroll. */
export function attachShaderFit(
  doc: Document,
  column: HTMLElement,
  code: HTMLElement,
): { refit(shown?: boolean): void } {
  const app = doc.getElementById('app');
  const active = () => doc.body.classList.contains('projector') && (app?.classList.contains('lecture') ?? false);
  // `shown: false` (the panel's classes say it is not on screen) skips the layout read: a step
  // change without the shader panel lays nothing out for it.
  const refit = (shown = true) => {
    if (!shown || !active() || code.getClientRects().length === 0) {
      if (code.style.maxHeight !== '') code.style.maxHeight = '';
      return;
    }
    // measured at the height style.css allows, so the box can grow as well as shrink
    code.style.maxHeight = '';
    const overflow = Math.max(0, column.scrollHeight - column.clientHeight);
    const cs = getComputedStyle(code);
    const row = Number.parseFloat(cs.lineHeight) || Number.parseFloat(cs.fontSize) * 1.2;
    const target = Math.floor(Math.max(2 * row + 12, code.clientHeight - overflow - 2));
    code.style.maxHeight = `${target}px`;
    // Aligned again on every refit (a step change, a size change: the web fonts' arrival rewraps
    // the lines); scrolling the box by hand causes none, so it stays where the reader put it.
    // The box's last line: main()'s second line reading u_basis (dp = geometry * (dT * u_basis));
    // the first of the marked lines is the uniform's declaration, the second p's line.
    const uses = code.querySelectorAll<HTMLElement>('.glsl__line--basis');
    const end = uses[2] ?? uses[uses.length - 1];
    const box = code.getBoundingClientRect();
    const bottom = box.bottom - Number.parseFloat(cs.borderBottomWidth) - 2;
    if (!end) return;
    code.scrollTop += end.getBoundingClientRect().bottom - bottom;
    // The top on a whole line: a line the box's top edge cuts (the scroll that ends at `end` falls
    // between rows) scrolls out of view, and the box shrinks by as much, so it still ends at `end`
    // and opens on a line a reader can read from its start.
    const clip = box.top + Number.parseFloat(cs.borderTopWidth);
    for (const line of code.querySelectorAll<HTMLElement>('.glsl__line')) {
      const r = line.getBoundingClientRect();
      if (r.bottom <= clip + 0.5) continue;
      const cut = Math.ceil(r.bottom - clip);
      if (r.top < clip - 0.5 && cut < target - 2 * row) {
        code.style.maxHeight = `${target - cut}px`;
        code.scrollTop += cut;
      }
      break;
    }
  };
  // in the next frame: a refit inside the observer's callback is a "ResizeObserver loop" error
  let frame = 0;
  const refitSoon = () => {
    if (frame === 0)
      frame = requestAnimationFrame(() => {
        frame = 0;
        refit();
      });
  };
  const observer = new ResizeObserver(refitSoon);
  observer.observe(column);
  for (const c of column.children) observer.observe(c);
  // A web font's arrival rewraps the code inside a box of the same size: no resize reports it.
  doc.fonts?.addEventListener('loadingdone', refitSoon);
  return { refit };
}
