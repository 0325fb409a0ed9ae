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
  if (!display || !host.isConnected) return null;
  // cleared before any read: the reads below then share one layout
  host.style.removeProperty('font-size');
  if (host.clientWidth === 0) return null;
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
 *
 * Measured once, written once: every read comes after the one write that clears the last fit, so
 * a fit forces one layout (a step change's whole page, which the frame would lay out anyway), and
 * the size is computed from the measurements at the CSS size (KaTeX sets everything in em, so
 * widths and heights scale with the font size). What a prediction cannot see — the maths' last
 * row hanging below its box, a strut wider than the line boxes — is checked after the frame's
 * layout, where reading costs nothing (`settleFit`, from a ResizeObserver). Returns the host's
 * width it fitted to (CSS px; 0: nothing was fitted).
 */
export function fitSize(host: HTMLElement, room?: () => Room, grow = MAX_GROW): number {
  // A host off the page has no layout: reading one would lay out the whole document for nothing.
  if (!host.isConnected) return 0;
  const display = host.querySelector<HTMLElement>('.katex-display');
  if (!display) return 0;
  host.style.removeProperty('font-size');
  const hostWidth = host.clientWidth;
  if (hostWidth === 0) return 0;
  const cs = getComputedStyle(host);
  const base = Number.parseFloat(cs.fontSize);
  const min = Number.parseFloat(cs.getPropertyValue('--tex-min')) || base * 0.6;
  const f = fits(host, display, room);
  let k = Math.min(1, f.byWidth);
  if (f.roomed) k = Math.min(f.byWidth, f.shrink ? f.byHeight : Math.max(1, f.byHeight), grow);
  let size = base;
  if (Math.abs(k - 1) > 0.02) size = Math.max(min, Math.floor(base * k * 97) / 100);
  else {
    // left at its CSS size, yet wider than its box (by less than 2 %): shrink by the overflow,
    // measured here at that very size
    const reach = over(host, display);
    if (reach > display.clientWidth + 0.5 && size > min)
      size = Math.max(min, Math.floor(size * (display.clientWidth / reach) * 98) / 100);
  }
  // A size the check after layout corrected, for these same measurements, is the size (else a
  // refit would predict the overflowing one again, and the check correct it again, each frame).
  const key = `${base}|${display.clientWidth}|${f.byWidth}|${f.byHeight}`;
  const fix = corrected.get(host);
  if (fix && fix.key === key) size = fix.size;
  if (size !== base) host.style.fontSize = `${size}px`;
  // a new size: its spill is measured afresh (settleFit), without the last size's padding
  const was = fitted.get(host);
  if (was && was.size !== size && (padded.get(host) ?? 0) > 0) {
    host.style.removeProperty('padding-bottom');
    padded.delete(host);
  }
  fitted.set(host, { size, min, key });
  watchFit(host, display);
  return hostWidth;
}

// What the last fit of each host set (CSS px), for the check after layout.
const fitted = new WeakMap<HTMLElement, { size: number; min: number; key: string }>();
// The sizes the check corrected, with the measurements they were predicted from.
const corrected = new WeakMap<HTMLElement, { key: string; size: number }>();
// The spill padding each host was given (CSS px).
const padded = new WeakMap<HTMLElement, number>();
// The display each host's check watches, and the host of each watched display.
const watchedOf = new WeakMap<HTMLElement, HTMLElement>();
const hostOf = new WeakMap<Element, HTMLElement>();

// Watches each fitted display's box: a new size (a fit changed it, or a new typesetting) is
// reported after layout, where the checks read for free. Created on first use (tests run in node).
let settler: ResizeObserver | null = null;
function watchFit(host: HTMLElement, display: HTMLElement): void {
  if (typeof ResizeObserver === 'undefined') return;
  settler ??= new ResizeObserver((entries) => {
    for (const e of entries) {
      const h = hostOf.get(e.target);
      if (h) settleFit(h);
    }
  });
  const was = watchedOf.get(host);
  if (was === display) return;
  if (was) settler.unobserve(was);
  watchedOf.set(host, display);
  hostOf.set(display, host);
  settler.observe(display);
}

/** How wide the maths reaches (CSS px): the display's scroll width, or the host's beyond it. */
const over = (host: HTMLElement, display: HTMLElement): number =>
  Math.max(display.scrollWidth, host.scrollWidth - (host.clientWidth - display.clientWidth));

/**
 * After layout, at the fitted size: shrink the maths again if it still overflows (glyph advances
 * do not scale exactly with the font size, KaTeX's struts can reach past the line boxes), and pad
 * the host by the maths' spill below its box. Reads layout where it is clean (the ResizeObserver's
 * callback `fitSize` arranges) and writes in the next frame: a write inside a ResizeObserver's
 * callback that resizes an observed box is a "ResizeObserver loop" error.
 */
export function settleFit(host: HTMLElement): void {
  const fit = fitted.get(host);
  const display = host.querySelector<HTMLElement>('.katex-display');
  if (!fit || !display || !host.isConnected || host.clientWidth === 0) return;
  const reach = over(host, display);
  const width = display.clientWidth;
  if (reach > width + 0.5 && fit.size > fit.min) {
    // shrink by the overflow; the next notification checks the new size
    const size = Math.max(fit.min, Math.floor(fit.size * (width / reach) * 98) / 100);
    fitted.set(host, { ...fit, size });
    corrected.set(host, { key: fit.key, size });
    later(host, () => {
      host.style.fontSize = `${size}px`;
    });
    return;
  }
  // KaTeX places a formula's rows by relative offsets, so the last row's line box can hang a few
  // px below the display's margin box: the maths box (`.tex`, a scroller for wide maths) then
  // scrolls vertically by that much, a scrollbar in Firefox (1400×862 projector, steps 3 and 8).
  // Pad the host by exactly the spill; more than half a line is not this and is left to show.
  const pad = padded.get(host) ?? 0;
  const cssPad = Number.parseFloat(getComputedStyle(host).paddingBottom) - pad;
  // with the padding in place the box hides that much of the spill (it can only have grown)
  const seen = host.scrollHeight - host.clientHeight;
  const spill = seen > 0 ? seen + pad : pad;
  const want = spill > 0 && spill <= fit.size / 2 ? spill : 0;
  if (Math.abs(want - pad) <= 0.5) return;
  padded.set(host, want);
  later(host, () => {
    if (want > 0) host.style.paddingBottom = `${cssPad + want}px`;
    else host.style.removeProperty('padding-bottom');
  });
}

// Writes of the checks, made in the next frame (one per host, the latest).
const writes = new Map<HTMLElement, () => void>();
let writeFrame = 0;
function later(host: HTMLElement, write: () => void): void {
  writes.set(host, write);
  if (writeFrame !== 0) return;
  writeFrame = requestAnimationFrame(() => {
    writeFrame = 0;
    const all = [...writes.values()];
    writes.clear();
    for (const w of all) w();
  });
}
