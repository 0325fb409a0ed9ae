/**
 * Figures for slides and handouts: "Save SVG" (the canvas view), "Save plots SVG", "Copy TikZ",
 * "Print step" and "Print all steps" (one step per page; see printView.ts). The documents come
 * from the pure writers in src/model (figures.ts); this module only binds the buttons.
 */
import type { View } from '../../math/space';
import { statePlotsSvg, stateSvg, stateTikz } from '../../model/figures/figures';
import type { Store } from '../../model/state/store';
import { byId } from '../kit/dom';
import type { Notice } from '../kit/notice';
import { attachPrint } from './printView';
import { copyText, download } from './toolsPanel';

const SVG_TYPE = 'image/svg+xml';

/** Bind the figure buttons; `view` is the canvas's current view. */
export function attachFigureExport(doc: Document, store: Store, notice: Notice, view: () => View): void {
  byId(doc, 'export-svg', HTMLButtonElement).addEventListener('click', () => {
    download(doc, new Blob([stateSvg(store.state, view())], { type: SVG_TYPE }), 'hermite-lab.svg');
  });
  byId(doc, 'export-plots-svg', HTMLButtonElement).addEventListener('click', () => {
    download(doc, new Blob([statePlotsSvg(store.state)], { type: SVG_TYPE }), 'hermite-lab-plots.svg');
  });
  byId(doc, 'copy-tikz', HTMLButtonElement).addEventListener('click', () => {
    void copyText(stateTikz(store.state, view()), notice, 'TikZ');
  });
  attachPrint(doc, store, view);
}
