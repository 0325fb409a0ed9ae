/**
 * The first frames' stand-in for the GL view (stage.ts, `firstFramesSvg`): the display list drawn
 * as an inline SVG, the same markup as "Save SVG" (figureSvg.ts). Chrome rasterises it with the
 * rest of the page in its first frame; a canvas there would first be copied into a shared image
 * on the main thread (~35 ms for a 1920×1080 page's canvas in a Chrome trace). Hidden from
 * assistive tech: it is a picture of the GL canvas, which carries the name.
 */
import type { View } from '../math/space';
import type { DisplayList, SceneRenderer } from '../model/display';
import { sceneSvgElement } from '../model/figureSvg';

const NO_TEXTS: readonly never[] = [];
const META = { title: '' } as const;

/** Draw into `host` (stacked over the canvases, same box) until dispose(), which empties and hides it. */
export function createSvgStandIn(host: HTMLElement): SceneRenderer {
  host.hidden = false;
  return {
    draw(list: DisplayList, view: View) {
      // Only while the GL view starts (a few frames): rebuilding the markup is fine there.
      host.innerHTML = sceneSvgElement(list, view, NO_TEXTS, META);
    },
    dispose() {
      host.hidden = true;
      host.replaceChildren();
    },
  };
}
