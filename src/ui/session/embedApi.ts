/**
 * The embed's postMessage interface (docs/embedding.md): reads requests from the embedding
 * parent window only, answers to that window at the origin it came from, and posts each exercise
 * verdict shown. The shape rules are pure (model/embedMessage); everything else is ignored
 * silently (counted in `ignored`, for tests).
 */
import {
  type EmbedReply,
  errorReply,
  exerciseReply,
  type MessageId,
  messageTooLarge,
  readMessage,
  sceneReply,
} from '../../model/io/embedMessage';
import { linkFor } from '../../model/io/link';
import type { PanelId } from '../../model/lessons/lecture';
import type { Store } from '../../model/state/store';
import { applyLink } from './session';
import type { ToolsPanel } from './toolsPanel';

/** A running embed interface. */
export interface EmbedApi {
  /** Messages ignored so far (wrong source, wrong shape, too large). */
  readonly ignored: number;
  /** Messages answered so far. */
  readonly answered: number;
  dispose(): void;
}

/**
 * Listen for the parent's messages on `win` (the embed's window). `early` are messages that came
 * while the app was starting (a parent may post on the iframe's load event, before the panels
 * exist); they are read first, in order, by the same rules.
 */
export function attachEmbedApi(
  win: Window,
  store: Store,
  tools: ToolsPanel,
  view: { readonly panels: readonly PanelId[]; readonly renderer?: '2d' | 'gl' },
  early: readonly MessageEvent[] = [],
): EmbedApi {
  let ignored = 0;
  let answered = 0;
  // Only a page that embeds this one has a parent other than itself.
  const parent = win.parent !== win ? win.parent : null;
  // The origin the parent last spoke from: unasked verdicts go there, and nowhere before it spoke.
  let parentOrigin: string | null = null;

  const post = (to: Window, origin: string, reply: EmbedReply) => {
    // An opaque origin ("null": a sandboxed or file:// parent) cannot be named; the reply still
    // goes only to the window that asked.
    to.postMessage(reply, origin === 'null' ? '*' : origin);
    answered++;
  };
  const currentLink = () =>
    linkFor({
      scene: store.state.scene,
      step: store.state.step,
      projector: store.state.projector,
      exercise: store.state.exercise,
      ...(view.renderer === '2d' ? { renderer: '2d' as const } : {}),
      embed: true,
      panels: view.panels,
    });
  const exercise = (id: MessageId | null) => exerciseReply(id, store.state.exercise, tools.verdict);

  const onMessage = (event: MessageEvent) => {
    if (parent === null || event.source !== parent || messageTooLarge(event.data)) {
      ignored++;
      return;
    }
    const r = readMessage(event.data);
    if (r.kind === 'ignore') {
      ignored++;
      return;
    }
    parentOrigin = event.origin;
    if (r.kind === 'refuse') {
      post(parent, event.origin, errorReply(r.id, r.errors));
      return;
    }
    const q = r.request;
    switch (q.type) {
      case 'setScene':
        applyLink(store, q.link); // the embed keeps its own panels: a scene message changes the scene
        post(parent, event.origin, sceneReply(q.id, currentLink()));
        return;
      case 'setStep':
        store.dispatch({ type: 'setStep', step: q.step });
        post(parent, event.origin, sceneReply(q.id, currentLink()));
        return;
      case 'getScene':
        post(parent, event.origin, sceneReply(q.id, currentLink()));
        return;
      case 'getExercise':
        post(parent, event.origin, exercise(q.id));
        return;
    }
  };
  tools.onVerdict(() => {
    if (parent && parentOrigin !== null) post(parent, parentOrigin, exercise(null));
  });
  for (const e of early) onMessage(e);
  win.addEventListener('message', onMessage);
  return {
    get ignored() {
      return ignored;
    },
    get answered() {
      return answered;
    },
    dispose() {
      win.removeEventListener('message', onMessage);
    },
  };
}
