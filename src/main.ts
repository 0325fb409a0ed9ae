/** Entry point: open the link or the autosaved work, start the app, expose it for tests and the bench. */
import './style.css';
import { type App, createApp, findElements } from './app';
import { parseLink, wantsEmbed } from './model/link';
import { attachEmbedApi, type EmbedApi } from './ui/embedApi';
import { showEmbedView } from './ui/embedView';
import { openingState } from './ui/session';
import { createSafeStorage } from './ui/storage';

declare global {
  interface Window {
    hermiteLab?: App;
    /** The postMessage interface, in the embedded view only. */
    hermiteLabEmbed?: EmbedApi;
  }
}

if (wantsEmbed(window.location.hash)) {
  // An embed is a view of its link: it neither reads nor writes the student's saved work (a
  // refused link opens the default scene, never the autosave) and does not follow the address.
  const link = parseLink(window.location.hash);
  const start = link.ok ? link.value : null;
  const panels = start?.panels ?? [];
  const showExercise = showEmbedView(document, panels);
  const app = createApp(findElements(document), { start, persist: false });
  // The exercise row shows while an exercise is open (from the link or a setScene message).
  showExercise(app.store.state.exercise !== null);
  app.store.subscribe((s, prev) => {
    if (s.exercise !== prev.exercise) showExercise(s.exercise !== null);
  });
  if (!link.ok) app.notice.show(`The link could not be read, so it was not applied: ${link.errors.join(' ')}`, 'error');
  window.hermiteLab = app;
  window.hermiteLabEmbed = attachEmbedApi(window, app.store, app.panels.tools, { panels, renderer: start?.renderer });
} else {
  const storage = createSafeStorage(() => window.localStorage);
  // Decided before the app starts, so a link never autosaves over work it has not kept yet.
  const { start, message } = openingState(window.location.hash, storage);
  const app = createApp(findElements(document), { start, persist: true, storage });
  if (message) app.notice.show(message.text, message.kind);
  window.hermiteLab = app;
}
// The app started, so the "could not start" note (index.html) goes.
document.getElementById('boot-note')?.remove();
