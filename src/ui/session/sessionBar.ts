/**
 * The session buttons: undo/redo/reset, copy link, projector, fullscreen, restore earlier work,
 * and the standing warning when the browser is not keeping the work.
 */

import { groupDigits } from '../../model/core/format';
import { fitsInLink, linkFor, MAX_LINK_LENGTH } from '../../model/io/link';
import type { AppState } from '../../model/state/intents';
import { defaultScene } from '../../model/state/scene';
import type { Store } from '../../model/state/store';
import { byId, patchAttr } from '../kit/dom';
import { createMemo } from '../kit/memo';
import type { Notice } from '../kit/notice';
import { showProjector } from './projector';
import type { Session } from './session';
import { copyText } from './toolsPanel';

/** The session bar. */
export interface SessionBar {
  update(state: AppState): void;
  /** Show or hide the "restore earlier work" offer. */
  showRestore(on: boolean): void;
  /** Say (once, until reload) that work is not being saved, with a Save scene (JSON) button. */
  showStorageWarning(reason: string): void;
}

/** Bind the session bar markup. */
export function createSessionBar(doc: Document, store: Store, session: () => Session, notice: Notice): SessionBar {
  const undo = byId(doc, 'undo', HTMLButtonElement);
  const redo = byId(doc, 'redo', HTMLButtonElement);
  const projector = byId(doc, 'projector', HTMLButtonElement);
  const fullscreen = byId(doc, 'fullscreen', HTMLButtonElement);
  const restore = byId(doc, 'restore', HTMLElement);
  const warning = byId(doc, 'storage-warning', HTMLElement);
  const warningText = byId(doc, 'storage-warning-text', HTMLElement);
  const long = byId(doc, 'link-too-long', HTMLElement);
  const longText = byId(doc, 'link-too-long-text', HTMLElement);
  // The same export as the tools panel's button, so there is one JSON writer.
  byId(doc, 'storage-save', HTMLButtonElement).addEventListener('click', () =>
    byId(doc, 'export-json', HTMLButtonElement).click(),
  );
  undo.addEventListener('click', () => session().undo());
  redo.addEventListener('click', () => session().redo());
  byId(doc, 'reset', HTMLButtonElement).addEventListener('click', () => {
    store.dispatch({ type: 'setScene', scene: defaultScene() });
    notice.show('Back to the default S-curve. Undo brings back what you had.');
  });
  byId(doc, 'copy-link', HTMLButtonElement).addEventListener('click', () => {
    session().flush();
    const s = store.state;
    const link = linkFor({
      scene: s.scene,
      step: s.step,
      projector: s.projector,
      exercise: s.exercise,
      view: s.workspace,
      casteljau: s.casteljau,
      dots: s.dots,
      playBy: s.playBy,
      overlays: s.overlays,
    });
    if (!fitsInLink(link)) {
      // a link no reader would open is not copied; the scene file holds any scene
      longText.textContent = `This scene is too long for a link (${groupDigits(link.length)} characters; links hold at most ${groupDigits(MAX_LINK_LENGTH)}). Save it as a scene file instead: Open scene reads it back whole.`;
      long.hidden = false;
      byId(doc, 'link-too-long-save', HTMLButtonElement).focus();
      return;
    }
    long.hidden = true;
    void copyText(window.location.href, notice, 'Link');
  });
  byId(doc, 'link-too-long-save', HTMLButtonElement).addEventListener('click', () => {
    long.hidden = true;
    byId(doc, 'export-json', HTMLButtonElement).click();
  });
  byId(doc, 'link-too-long-close', HTMLButtonElement).addEventListener('click', () => (long.hidden = true));
  projector.addEventListener('click', () => store.dispatch({ type: 'setProjector', on: !store.state.projector }));
  fullscreen.hidden = !doc.fullscreenEnabled;
  fullscreen.addEventListener('click', () => {
    if (doc.fullscreenElement) void doc.exitFullscreen();
    else void doc.documentElement.requestFullscreen().catch(() => notice.show('Fullscreen was refused.', 'error'));
  });
  byId(doc, 'restore-yes', HTMLButtonElement).addEventListener('click', () => session().restorePrevious());
  byId(doc, 'restore-no', HTMLButtonElement).addEventListener('click', () => session().dismissPrevious());
  const projectorShown = createMemo<[boolean]>();
  return {
    update(state) {
      // written only when they change (a write restyles the button, every frame)
      if (undo.disabled === session().canUndo) undo.disabled = !session().canUndo;
      if (redo.disabled === session().canRedo) redo.disabled = !session().canRedo;
      if (projectorShown.changed(state.projector)) {
        patchAttr(projector, 'aria-pressed', String(state.projector));
        showProjector(doc, state.projector);
      }
    },
    showRestore(on) {
      restore.hidden = !on;
    },
    showStorageWarning(reason) {
      if (!warning.hidden) return;
      warningText.textContent = `Your work is not being saved in this browser (${reason}). Save scene (JSON) keeps a copy.`;
      warning.hidden = false;
    },
  };
}
