/** Entry point: open the link or the autosaved work, start the app, expose it for tests and the bench. */
import './style.css';
import { type App, createApp, findElements } from './app';
import { keepDisplaced, startingState } from './ui/session';

declare global {
  interface Window {
    hermiteLab?: App;
  }
}

const { start, displaced, errors } = startingState(window.location.hash);
// A link never silently destroys different saved work: keep it one click away.
if (displaced) keepDisplaced(displaced);
const app = createApp(findElements(document), { start, persist: true });
if (displaced) document.getElementById('restore')?.removeAttribute('hidden');
if (errors.length > 0)
  app.notice.show(`The link could not be read, so it was not applied: ${errors.join(' ')}`, 'error');
else if (!window.location.hash && start) app.notice.show('Restored your work from last time.');
window.hermiteLab = app;
// The app started, so the "could not start" note (index.html) goes.
document.getElementById('boot-note')?.remove();
