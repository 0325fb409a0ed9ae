/**
 * Which watched elements are scrolled into view, as an input of the panels' per-frame updates: a
 * panel scrolled out of the viewport (or out of the side column's scroll box) is not repainted
 * each frame, and catches up when it comes back (the observer asks for a frame then). Only
 * "laid out and outside the viewport" counts as off screen: an element not laid out at all
 * (display: none, `hidden`) or not yet reported is taken as on screen, because whether it shows
 * is decided elsewhere, synchronously (the workspace tabs hide whole sections in the same frame
 * that shows another), and an IntersectionObserver reports only after the next layout.
 */

/** Scroll visibility of a set of elements. */
export interface OnScreen {
  /** Start watching `el` (on screen until the observer says otherwise). */
  watch(el: Element): void;
  /** False only while `el` is laid out and outside the viewport (plus the margin). */
  shown(el: Element): boolean;
  dispose(): void;
}

/**
 * Watch elements against the viewport, `margin` CSS px around it (so a panel about to scroll
 * into the page's view is already current); `onShow` runs when one comes into view. The margin
 * widens the viewport only: a panel scrolled into the side column's own scroll box is reported as
 * it enters, and so is current one frame later (the observer asks for that frame).
 */
export function createOnScreen(onShow: () => void, margin = 200): OnScreen {
  const out = new WeakSet<Element>();
  const io =
    typeof IntersectionObserver === 'undefined'
      ? null
      : new IntersectionObserver(
          (entries) => {
            let back = false;
            for (const e of entries) {
              // a box of no size is one not laid out (display: none): not this observer's call
              const laidOut = e.boundingClientRect.width > 0 || e.boundingClientRect.height > 0;
              if (e.isIntersecting || !laidOut) {
                if (out.delete(e.target)) back = true;
              } else out.add(e.target);
            }
            if (back) onShow();
          },
          { rootMargin: `${margin}px` },
        );
  return {
    watch(el) {
      io?.observe(el);
    },
    shown: (el) => !out.has(el),
    dispose() {
      io?.disconnect();
    },
  };
}
