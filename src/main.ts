/** Entry point: open the link or the autosaved work, start the app, expose it for tests and the bench. */
import './style.css';
import { type App, createApp, findElements } from './app';
import { openingState } from './ui/session';
import { createSafeStorage } from './ui/storage';

declare global {
  interface Window {
    hermiteLab?: App;
  }
}

const storage = createSafeStorage(() => window.localStorage);
// Decided before the app starts, so a link never autosaves over work it has not kept yet.
const { start, message } = openingState(window.location.hash, storage);
const app = createApp(findElements(document), { start, persist: true, storage });
if (message) app.notice.show(message.text, message.kind);
window.hermiteLab = app;
// The app started, so the "could not start" note (index.html) goes.
document.getElementById('boot-note')?.remove();
