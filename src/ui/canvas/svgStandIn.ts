/**
 * The first frames' stand-in for the GL view (stage.ts, `firstFramesSvg`): the display list drawn
 * as an inline SVG, the same markup as "Save SVG" (figureSvg.ts). Chrome rasterises it with the
 * rest of the page in its first frame; a canvas there would first be copied into a shared image
 * on the main thread (~35 ms for a 1920×1080 page's canvas in a Chrome trace). Hidden from
 * assistive tech: it is a picture of the GL canvas, which carries the name.
 */
import type { View } from '../../math/space';
import type { DisplayList } from '../../model/display/display';
import { sceneSvgElement } from '../../model/figures/figureSvg';
import type { AppState } from '../../model/state/intents';
import type { Renderer } from '../../render/renderer';
import { importSvg } from '../kit/dom';
import { createMemo } from '../kit/memo';

const NO_TEXTS: readonly never[] = [];
const META = { title: '' } as const;

/** Draw into `host` (stacked over the canvases, same box) until dispose(), which empties and hides it. */
export function createSvgStandIn(host: HTMLElement): Renderer {
  host.hidden = false;
  // What the markup shows now: a frame whose list was filled from the same state and view
  // (the display list is memoised on them) draws the same picture, so it is not built again.
  const drawn = createMemo<[AppState | null, View]>();
  return {
    draw(list: DisplayList, view: View) {
      // remembered even for a list of no state, which is always drawn
      const same = !drawn.changed(list.source, view);
      if (list.source !== null && same) return;
      // Parsed as XML into SVG elements (importSvg: no HTML parsing of a string); it holds no text
      // of the user's (no labels: NO_TEXTS, an empty title). Only while the GL view starts.
      const svg = importSvg(host.ownerDocument, sceneSvgElement(list, view, NO_TEXTS, META));
      if (svg) host.replaceChildren(svg);
      else host.replaceChildren(); // never: the markup is ours (figureSvg's tests parse it)
    },
    dispose() {
      host.hidden = true;
      host.replaceChildren();
    },
  };
}
