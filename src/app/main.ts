/**
 * Entry point: open the link or the autosaved work, draw the first curve frame, then load and
 * start the rest of the app; expose it for tests and the bench, with the bench's probes attached
 * here from outside the app (the frame recorder; GL byte counts are the bench's own wrapper).
 */
import '../ui/style.css';
import { EARLY_LIMIT, earlyOverflowReply } from '../model/io/embedMessage';
import { parseLink, wantsEmbed } from '../model/io/link';
import { lessonTexTable } from '../ui/kit/lessonTexTable';
import type { EmbedApi } from '../ui/session/embedApi';
import { showEmbedView } from '../ui/session/embedView';
import { openingState } from '../ui/session/session';
import { createSafeStorage } from '../ui/session/storage';
import { type AppBoot, bootApp, findElements } from './boot';
import type { App } from './compose';
import { afterFirstContentfulPaint } from './frameLoop';
import { attachFrameRecorder, type FrameRecorder } from './frameRecorder';

declare global {
  interface Window {
    hermiteLab?: App;
    /** Records frame timings for the bench (scripts/bench.mjs). */
    hermiteLabRecorder?: FrameRecorder;
    /** The postMessage interface, in the embedded view only. */
    hermiteLabEmbed?: EmbedApi;
  }
}

/**
 * Draw the first curve frame now and build the rest once it is on screen: the panels' first
 * build, typesetting and layout take longer than the curve, and a lecture hall sees the curve
 * first. Nothing is rendered before this module has drawn (`blocking="render"` on the built
 * page's script, scripts/renderBlocking.ts), so the page's first paint shows the curve. The rest
 * of the app is its own chunk (compose.ts), fetched and started once that paint has been presented:
 * imported at once, its compile and stylesheet competed with the paint and made it later
 * (docs/renderers.md, "The first frames"). `ready` runs with the whole app.
 */
const start = (boot: AppBoot, ready: (app: App) => Promise<void> | void) => {
  afterFirstContentfulPaint(() => {
    // A page opened on a lesson step shows the lessons' typeset maths in its first frame: that
    // table's chunk (lessonTexTable.ts) comes with the rest of the app, and the app waits for both.
    // Explore does not fetch it until a step is on its way (lessonTexTable.ts). A table that fails
    // to load is left to the panels (texPanel.ts: KaTeX typesets the step instead).
    const lessons = boot.store.state.step > 0 ? lessonTexTable.load().catch(() => null) : null;
    Promise.all([import('./compose'), lessons])
      .then(async ([{ finishApp }]) => {
        // Shown before the panels are built: building them measures them (the maths' fit, the
        // plots' style), and a measure inside `content-visibility: hidden` (style.css, .booting)
        // renders the hidden subtree anyway, with a console warning for each. The first frame,
        // which .booting was for, is on screen already.
        document.documentElement.classList.remove('booting');
        const app = finishApp(boot);
        await ready(app);
        window.hermiteLabRecorder = attachFrameRecorder(app);
        window.hermiteLab = app;
        // The app started, so the "could not start" note (index.html) goes.
        document.getElementById('boot-note')?.remove();
      })
      .catch((e: unknown) => {
        console.error(e);
        // The chunk did not load (offline after an update, a network error) or starting failed.
        boot.el.glError.textContent = `Hermite Lab could not start (${e instanceof Error ? e.message : String(e)}). Reload the page to try again.`;
        boot.el.glError.hidden = false;
      });
  });
};

if (wantsEmbed(window.location.hash)) {
  // An embed is a view of its link: it neither reads nor writes the student's saved work (a
  // refused link opens the default scene, never the autosave) and does not follow the address.
  const link = parseLink(window.location.hash);
  const opening = link.ok ? link.value : null;
  const panels = opening?.panels ?? [];
  const showExercise = showEmbedView(document, panels);
  // Messages the parent posts before the app has finished starting are kept and read once it
  // has. Only the parent's: embedApi.ts hears no one else, and a sibling posting junk filled the
  // queue and silenced the parent's requests (docs/embedding.md, "While the embed starts").
  const early: MessageEvent[] = [];
  const parentWindow = window.parent !== window ? window.parent : null;
  const keep = (e: MessageEvent) => {
    if (parentWindow === null || e.source !== parentWindow) return;
    if (early.length < EARLY_LIMIT) {
      early.push(e);
      return;
    }
    const refused = earlyOverflowReply(e.data);
    if (refused) parentWindow.postMessage(refused, e.origin === 'null' ? '*' : e.origin);
  };
  window.addEventListener('message', keep);
  const embedApi = import('../ui/session/embedApi');
  start(bootApp(findElements(document), { start: opening, persist: false, firstFramesSvg: true }), async (app) => {
    // The exercise row shows while an exercise is open (from the link or a setScene message).
    showExercise(app.store.state.exercise !== null);
    app.store.subscribe((s, prev) => {
      if (s.exercise !== prev.exercise) showExercise(s.exercise !== null);
    });
    if (!link.ok)
      app.notice.show(`The link could not be read, so it was not applied: ${link.errors.join(' ')}`, 'error');
    const { attachEmbedApi } = await embedApi;
    window.removeEventListener('message', keep);
    const view = { panels, renderer: opening?.renderer };
    window.hermiteLabEmbed = attachEmbedApi(window, app.store, app.panels.tools, view, early);
  });
} else {
  const storage = createSafeStorage(() => window.localStorage);
  // Decided before the app starts, so a link never autosaves over work it has not kept yet.
  const { start: opening, message } = openingState(window.location.hash, storage);
  start(bootApp(findElements(document), { start: opening, persist: true, storage, firstFramesSvg: true }), (app) => {
    if (message) app.notice.show(message.text, message.kind);
  });
}
