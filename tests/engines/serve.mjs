// The built app for the engine smoke tests: `vite preview` of dist/ with the error recorder
// (recorder.js) put first in the page, and a private X display for the engines that need one.
import { spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { preview } from 'vite';

const RECORDER_PATH = '/engines-recorder.js';
const recorder = readFileSync(new URL('./recorder.js', import.meta.url), 'utf8');

/** Preview plugin: index.html gains the recorder's <script> before the app's module script. */
const recorderPlugin = {
  name: 'hermite-lab-engines-recorder',
  configurePreviewServer(server) {
    // Registered directly (not returned), so it runs before Vite's static files.
    server.middlewares.use((req, res, next) => {
      const path = (req.url ?? '/').split('?')[0];
      if (path === RECORDER_PATH) {
        res.setHeader('Content-Type', 'text/javascript; charset=utf-8');
        res.end(recorder);
        return;
      }
      if (path !== '/' && path !== '/index.html') return next();
      const html = readFileSync('dist/index.html', 'utf8');
      // After the CSP <meta>, so the policy the app ships is the one in force for the recorder too.
      const at = html.indexOf('<meta name="viewport"');
      if (at < 0) return next(new Error('dist/index.html: no viewport <meta> to put the recorder before'));
      res.setHeader('Content-Type', 'text/html; charset=utf-8');
      res.setHeader('Cache-Control', 'no-store');
      res.end(`${html.slice(0, at)}<script src=".${RECORDER_PATH}"></script>\n    ${html.slice(at)}`);
    });
  },
};

/** Serve dist/ with the recorder on 127.0.0.1; returns { url, close }. */
export async function serveWithRecorder() {
  const server = await preview({
    preview: { host: '127.0.0.1', port: 0, strictPort: false },
    plugins: [recorderPlugin],
    logLevel: 'silent',
  });
  const url = server.resolvedUrls?.local?.[0];
  if (!url) throw new Error('vite preview did not report a URL');
  return { url, close: () => server.close() };
}

/**
 * Start Xvfb on a free display (it picks one and prints its number: -displayfd), big enough for the
 * largest window the scenario opens. Returns { display: ':N', close }.
 */
export function startXvfb() {
  return new Promise((resolve, reject) => {
    const x = spawn('Xvfb', ['-displayfd', '1', '-screen', '0', '1600x1000x24', '-nolisten', 'tcp'], {
      stdio: ['ignore', 'pipe', 'pipe'],
    });
    let out = '';
    let err = '';
    const timer = setTimeout(() => {
      x.kill();
      reject(new Error(`Xvfb did not start in 20 s: ${err.trim()}`));
    }, 20_000);
    x.on('error', (e) => {
      clearTimeout(timer);
      reject(new Error(`cannot run Xvfb (apt-get install xvfb xauth): ${e.message}`));
    });
    x.stderr.on('data', (d) => {
      err += d;
    });
    x.stdout.on('data', (d) => {
      out += d;
      const m = /^(\d+)\n/.exec(out);
      if (!m) return;
      clearTimeout(timer);
      resolve({
        display: `:${m[1]}`,
        close: () =>
          new Promise((done) => {
            if (x.exitCode !== null) return done(undefined);
            x.once('exit', () => done(undefined));
            x.kill();
          }),
      });
    });
  });
}
