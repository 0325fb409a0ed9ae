/** Entry point: start the app on index.html's markup and expose it for tests and the bench. */
import './style.css';
import { type App, createApp, findElements } from './app';

declare global {
  interface Window {
    hermiteLab?: App;
  }
}

window.hermiteLab = createApp(findElements(document));
