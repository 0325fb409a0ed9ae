/**
 * A typeset live number's box as a relayout boundary (docs/performance.md, "Where a t-scrub update
 * goes"). Chromium lays a changed text out again with every ancestor up to the nearest box whose
 * size cannot depend on it; inside KaTeX that is the document, through two nested tables per
 * matrix cell (~28 layout objects a slot, ~90 an update). A box of fixed width and height that
 * clips its overflow and paints in a layer of its own (style.css `.hl-box`) stops both the layout
 * and the repaint at the number. It is given only while the number surely fits the width that box
 * would have had anyway — the slot's minimum width (.hl-n, .hl-t) or the number's own width for an
 * inline slot (.hl-i) — so nothing moves, and nothing is clipped; a number that does not fit
 * (a coordinate past ±9.99 in .hl-n) or a font other than KaTeX's lets the box grow as before.
 */

/** KaTeX_Main's advance widths in em (fontMetricsData) of the characters a live number uses. */
const ADVANCE_EM: Readonly<Record<string, number>> = {
  '0': 0.5,
  '1': 0.5,
  '2': 0.5,
  '3': 0.5,
  '4': 0.5,
  '5': 0.5,
  '6': 0.5,
  '7': 0.5,
  '8': 0.5,
  '9': 0.5,
  '.': 0.27778,
  '\u2212': 0.77778,
  '+': 0.77778,
};

/** The slot classes' minimum widths in em, as style.css sets them (.hl-i has none). */
const MIN_WIDTH_EM: Readonly<Record<string, number>> = { 'hl-n': 2.6, 'hl-t': 2.3 };

/** The width `text` takes in KaTeX_Main, in em; null for a character outside the table. */
export function numberWidthEm(text: string): number | null {
  let w = 0;
  for (const ch of text) {
    const a = ADVANCE_EM[ch];
    if (a === undefined) return null;
    w += a;
  }
  return w;
}

// The advances above are KaTeX_Main's: until that font is in use the numbers are set in a
// fallback whose digits may be wider, so no box is fixed before it has loaded.
let fontReady = false;
const katexFontReady = (doc: Document): boolean => {
  if (!fontReady) fontReady = doc.fonts?.check('16px KaTeX_Main') === true;
  return fontReady;
};

// Each box's width as last written ('' = no box), so an unchanged one writes nothing.
const written = new WeakMap<HTMLElement, string>();

/**
 * After a slot's number was set to `text`: make its box (the `\htmlClass` span around the slot
 * element `el`) a fixed box if the number fits it, or let it size itself again.
 */
export function boxSlot(el: Element, text: string): void {
  const box = el.parentElement;
  if (box === null) return;
  const { classList } = box;
  const kind = classList.contains('hl-i') ? 'hl-i' : classList.contains('hl-n') ? 'hl-n' : 'hl-t';
  if (!classList.contains(kind)) return; // not a sized slot (a sign, a label)
  const need = numberWidthEm(text);
  const min = MIN_WIDTH_EM[kind];
  let width = '';
  if (need !== null && need > 0 && katexFontReady(el.ownerDocument)) {
    // 0.01 em to spare: the shaped width is the sum of the advances to a fraction of a pixel
    if (min === undefined) width = `${need.toFixed(5)}em`;
    else if (need <= min - 0.01) width = `${min}em`;
  }
  if ((written.get(box) ?? '') === width) return;
  written.set(box, width);
  if (width === '') {
    classList.remove('hl-box');
    box.style.removeProperty('--hl-w');
  } else {
    box.style.setProperty('--hl-w', width);
    if (!classList.contains('hl-box')) classList.add('hl-box');
  }
}
