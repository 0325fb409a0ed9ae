/**
 * Figures for slides and handouts: "Save SVG" (the canvas view), "Save plots SVG", "Copy TikZ",
 * "Print step" and "Print all steps" (one step per page; see printView.ts). The documents come
 * from the pure writers in src/model (figures.ts, figureDocs.ts); this module only binds the buttons.
 */
import type { View } from '../../math/space';
import type * as FigureDocs from '../../model/figures/figureDocs';
import { stateSvg } from '../../model/figures/figures';
import type { Store } from '../../model/state/store';
import { byId } from '../kit/dom';
import type { Notice } from '../kit/notice';
import { attachPrint } from './printView';
import { copyText, download } from './toolsPanel';

const SVG_TYPE = 'image/svg+xml';

// The TikZ and plots writers are a chunk of their own, fetched when a pointer or the focus first
// reaches one of their buttons, so a click normally finds them loaded and runs synchronously
// (Safari lets a click write the clipboard only from the click itself). The SVG figure stays
// here: printing builds it synchronously in `beforeprint` (printView.ts).
let docs: typeof FigureDocs | null = null;
let loading: Promise<typeof FigureDocs> | null = null;
const loadDocs = (): Promise<typeof FigureDocs> => {
  loading ??= import('../../model/figures/figureDocs').then(
    (m) => {
      docs = m;
      return m;
    },
    (e: unknown) => {
      loading = null; // a later approach or click tries again
      throw e;
    },
  );
  return loading;
};

/** Bind the figure buttons; `view` is the canvas's current view. */
export function attachFigureExport(doc: Document, store: Store, notice: Notice, view: () => View): void {
  const withDocs = (use: (d: typeof FigureDocs) => void) => {
    if (docs) use(docs);
    else
      loadDocs().then(use, (e: unknown) =>
        notice.show(
          `The figure could not be made (${e instanceof Error ? e.message : String(e)}). Reload the page to try again.`,
          'error',
        ),
      );
  };
  const later = (id: string, run: (d: typeof FigureDocs) => void) => {
    const button = byId(doc, id, HTMLButtonElement);
    const approach = () => void loadDocs().catch(() => {}); // the click reports a failure
    button.addEventListener('pointerover', approach);
    button.addEventListener('focus', approach);
    button.addEventListener('click', () => withDocs(run));
  };
  byId(doc, 'export-svg', HTMLButtonElement).addEventListener('click', () => {
    download(doc, new Blob([stateSvg(store.state, view())], { type: SVG_TYPE }), 'hermite-lab.svg');
  });
  later('export-plots-svg', (d) => {
    download(doc, new Blob([d.statePlotsSvg(store.state)], { type: SVG_TYPE }), 'hermite-lab-plots.svg');
  });
  later('copy-tikz', (d) => {
    void copyText(d.stateTikz(store.state, view()), notice, 'TikZ');
  });
  attachPrint(doc, store, view);
}
