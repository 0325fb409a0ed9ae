/**
 * Sizing typeset maths to its room (CSS px throughout): shrink to the host's width, grow into the
 * side column's free height (a lecture step's panel), and say how large a layout could be set so
 * a panel can choose between a formula's wide and narrow layouts. Reads layout: run on
 * typesetting, on resize and when a number's length changed — never on an ordinary drag frame.
 */

/** The height the maths may take, and whether it must shrink to it (projector mode: no scrolling). */
export interface Room {
  readonly height: number;
  readonly shrink: boolean;
}

/** Largest factor a panel's maths grows by to fill free room (the step panel in a lecture step). */
export const MAX_GROW = 1.9;

/**
 * The same for maths written to fill a column (a formula with a narrow layout: the lecture's short
 * steps 1–4, whose four to eight equations would otherwise stop at the top half of a projector's column).
 */
export const FILL_GROW = 3;

/** The width of the typeset maths' own line boxes (CSS px; 0 when there are none). */
export function mathsWidth(host: HTMLElement): number {
  let lo = Number.POSITIVE_INFINITY;
  let hi = Number.NEGATIVE_INFINITY;
  for (const b of host.querySelectorAll('.katex-display .katex-html > *')) {
    const r = b.getBoundingClientRect();
    lo = Math.min(lo, r.left);
    hi = Math.max(hi, r.right);
  }
  return Number.isFinite(hi - lo) ? hi - lo : 0;
}

/** The factors the maths at the host's CSS size fits by: its width, and its room's height. */
function fits(host: HTMLElement, display: HTMLElement, room?: () => Room) {
  // the maths' own width: the union of KaTeX's line boxes (the display block is as wide as the host)
  const own = mathsWidth(host);
  const overflow = display.scrollWidth > display.clientWidth + 0.5 ? display.scrollWidth : 0;
  const need = own > 0 ? Math.max(own, overflow) : display.scrollWidth;
  const byWidth = display.clientWidth / Math.max(1, need);
  const r = room?.();
  const byHeight = r ? r.height / Math.max(1, display.offsetHeight) : Number.POSITIVE_INFINITY;
  return { byWidth, byHeight, shrink: r?.shrink ?? false, roomed: r !== undefined };
}

/** How large one layout of a formula can be set in its room. */
export interface LayoutFit {
  /** Its size as a factor of the CSS size (width- and height-bound, at most the growth limit). */
  readonly k: number;
  /** The smallest factor allowed (--tex-min over the CSS size): below it the layout would overflow. */
  readonly floor: number;
  /** The area of its box at that size (CSS px²): how much of the room it fills. */
  readonly area: number;
}

/**
 * How large the maths now in `host` could be set in its room (null when nothing is typeset).
 * Leaves the host at its CSS size.
 */
export function layoutFit(host: HTMLElement, room: () => Room, grow = MAX_GROW): LayoutFit | null {
  const display = host.querySelector<HTMLElement>('.katex-display');
  if (!display || host.clientWidth === 0) return null;
  host.style.removeProperty('font-size');
  const cs = getComputedStyle(host);
  const base = Number.parseFloat(cs.fontSize);
  const min = Number.parseFloat(cs.getPropertyValue('--tex-min')) || base * 0.6;
  const f = fits(host, display, room);
  const k = Math.min(f.byWidth, f.byHeight, grow);
  return { k, floor: min / base, area: k * k * mathsWidth(host) * display.offsetHeight };
}

/**
 * Of several layouts' fits, the one that fills its room best: among those that fit without going
 * under the floor and are set nearly as large as the largest (≥ 85 %, so legibility comes first),
 * the one covering the most area; `current` stays unless another covers clearly more (≥ 5 %).
 */
export function bestLayout(fitsOf: readonly (LayoutFit | null)[], current: number): number {
  const ok = fitsOf.map((f) => f !== null && f.k >= f.floor - 0.005);
  const kMax = Math.max(0, ...fitsOf.map((f, i) => (ok[i] && f ? f.k : 0)));
  if (kMax === 0) {
    // nothing fits above its floor: the largest
    let best = current;
    for (const [i, f] of fitsOf.entries()) if (f && f.k > (fitsOf[best]?.k ?? 0)) best = i;
    return best;
  }
  const candidate = (i: number) => ok[i] === true && (fitsOf[i]?.k ?? 0) >= 0.85 * kMax;
  let best = candidate(current) ? current : -1;
  for (const [i, f] of fitsOf.entries()) {
    if (!f || !candidate(i)) continue;
    const to = best < 0 ? 0 : (fitsOf[best]?.area ?? 0) * (best === current ? 1.05 : 1);
    if (f.area > to) best = i;
  }
  return best < 0 ? current : best;
}

/**
 * Size the typeset maths to its room: shrink it to the host's width when it is wider, never below
 * the CSS custom property --tex-min (in projector mode the legibility floor; then the layout must
 * make room); and, given `room` (the height it may take), grow it to fill the free space of the
 * side column, by at most `grow`.
 */
export function fitSize(host: HTMLElement, room?: () => Room, grow = MAX_GROW): void {
  const display = host.querySelector<HTMLElement>('.katex-display');
  if (!display || host.clientWidth === 0) return;
  host.style.removeProperty('font-size');
  host.style.removeProperty('padding-bottom');
  const cs = getComputedStyle(host);
  const base = Number.parseFloat(cs.fontSize);
  const min = Number.parseFloat(cs.getPropertyValue('--tex-min')) || base * 0.6;
  const f = fits(host, display, room);
  let k = Math.min(1, f.byWidth);
  if (f.roomed) k = Math.min(f.byWidth, f.shrink ? f.byHeight : Math.max(1, f.byHeight), grow);
  let size = base;
  if (Math.abs(k - 1) > 0.02) {
    size = Math.max(min, Math.floor(base * k * 97) / 100);
    host.style.fontSize = `${size}px`;
  }
  // The line boxes can under-measure (KaTeX's struts, a scrollbar that came with the new size):
  // while the maths still overflows and may shrink, shrink by the overflow, a few times at most.
  const over = () => Math.max(display.scrollWidth, host.scrollWidth - (host.clientWidth - display.clientWidth));
  for (let i = 0; i < 3 && over() > display.clientWidth + 0.5 && size > min; i++) {
    size = Math.max(min, Math.floor(size * (display.clientWidth / over()) * 98) / 100);
    host.style.fontSize = `${size}px`;
  }
  // KaTeX places a formula's rows by relative offsets, so the last row's line box can hang a few
  // px below the display's margin box: the maths box (`.tex`, a scroller for wide maths) then
  // scrolls vertically by that much, a scrollbar in Firefox (1400×862 projector, steps 3 and 8).
  // Pad the host by exactly the spill; more than half a line is not this and is left to show.
  const spill = host.scrollHeight - host.clientHeight;
  if (spill > 0 && spill <= size / 2) host.style.paddingBottom = `${Number.parseFloat(cs.paddingBottom) + spill}px`;
}
