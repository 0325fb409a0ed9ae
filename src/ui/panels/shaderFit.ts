/**
 * Projector mode, lecture step: the side column may not scroll, so the code box of the shader panel
 * takes the height the column leaves (never below two lines), and scrolls to where main()
 * reads u_basis. It is the last to adjust: the step's maths has already fitted itself (lecturePanel)
 * when this runs. Measures layout only when the step, the mode or a size changed, never per frame.
 */

/** Keep `code` (a scrolling box inside `column`) small enough for the column not to scroll. */
export function attachShaderFit(
  doc: Document,
  column: HTMLElement,
  code: HTMLElement,
): { refit(shown?: boolean): void } {
  const app = doc.getElementById('app');
  const active = () => doc.body.classList.contains('projector') && (app?.classList.contains('lecture') ?? false);
  let scrolled = false;
  // `shown: false` (the panel's classes say it is not on screen) skips the layout read: a step
  // change without the shader panel lays nothing out for it.
  const refit = (shown = true) => {
    if (!shown || !active() || code.getClientRects().length === 0) {
      if (code.style.maxHeight !== '') code.style.maxHeight = '';
      scrolled = false;
      return;
    }
    const overflow = column.scrollHeight - column.clientHeight;
    const line = Number.parseFloat(getComputedStyle(code).fontSize) * 1.2; // style.css line-height
    const target = Math.max(2 * line + 12, code.clientHeight - overflow - 2);
    if (Math.abs(target - code.clientHeight) > 1) code.style.maxHeight = `${Math.floor(target)}px`;
    if (!scrolled) {
      // the first line after the declaration that reads u_basis (where the basis is evaluated),
      // 40 % of the way down: T and dT are built on the lines above it
      const uses = code.querySelectorAll<HTMLElement>('.glsl__line--basis');
      const at = uses[1] ?? uses[0];
      if (at)
        code.scrollTop += at.getBoundingClientRect().top - code.getBoundingClientRect().top - code.clientHeight * 0.4;
      scrolled = true;
    }
  };
  // in the next frame: a refit inside the observer's callback is a "ResizeObserver loop" error
  let frame = 0;
  const observer = new ResizeObserver(() => {
    if (frame === 0)
      frame = requestAnimationFrame(() => {
        frame = 0;
        refit();
      });
  });
  observer.observe(column);
  for (const c of column.children) observer.observe(c);
  return { refit };
}
