/** Entry point: open the link or the autosaved work, start the app, expose it for tests and the bench. */
import './style.css';
import { type App, type AppBoot, bootApp, findElements } from './app';
import { parseLink, wantsEmbed } from './model/link';
import { attachEmbedApi, type EmbedApi } from './ui/embedApi';
import { showEmbedView } from './ui/embedView';
import { afterNextPaint } from './ui/frameLoop';
import { openingState } from './ui/session';
import { createSafeStorage } from './ui/storage';

declare global {
  interface Window {
    hermiteLab?: App;
    /** The postMessage interface, in the embedded view only. */
    hermiteLabEmbed?: EmbedApi;
  }
}

/**
 * Draw the first curve frame now and build the rest once it is on screen: the panels' first
 * build, typesetting and layout take longer than the curve, and a lecture hall sees the curve
 * first. `ready` runs with the whole app.
 */
const start = (boot: AppBoot, ready: (app: App) => void) => {
  afterNextPaint(() => {
    performance.mark('hermite:first-curve-painted');
    const app = boot.finish();
    ready(app);
    window.hermiteLab = app;
    // The app started, so the "could not start" note (index.html) goes.
    document.getElementById('boot-note')?.remove();
  });
};

if (wantsEmbed(window.location.hash)) {
  // An embed is a view of its link: it neither reads nor writes the student's saved work (a
  // refused link opens the default scene, never the autosave) and does not follow the address.
  const link = parseLink(window.location.hash);
  const opening = link.ok ? link.value : null;
  const panels = opening?.panels ?? [];
  const showExercise = showEmbedView(document, panels);
  // Messages posted before the app has finished starting are kept and read once it has.
  const early: MessageEvent[] = [];
  const keep = (e: MessageEvent) => {
    if (early.length < 64) early.push(e);
  };
  window.addEventListener('message', keep);
  start(bootApp(findElements(document), { start: opening, persist: false, firstFrames2d: true }), (app) => {
    // The exercise row shows while an exercise is open (from the link or a setScene message).
    showExercise(app.store.state.exercise !== null);
    app.store.subscribe((s, prev) => {
      if (s.exercise !== prev.exercise) showExercise(s.exercise !== null);
    });
    if (!link.ok)
      app.notice.show(`The link could not be read, so it was not applied: ${link.errors.join(' ')}`, 'error');
    window.removeEventListener('message', keep);
    const view = { panels, renderer: opening?.renderer };
    window.hermiteLabEmbed = attachEmbedApi(window, app.store, app.panels.tools, view, early);
  });
} else {
  const storage = createSafeStorage(() => window.localStorage);
  // Decided before the app starts, so a link never autosaves over work it has not kept yet.
  const { start: opening, message } = openingState(window.location.hash, storage);
  start(bootApp(findElements(document), { start: opening, persist: true, storage, firstFrames2d: true }), (app) => {
    if (message) app.notice.show(message.text, message.kind);
  });
}
