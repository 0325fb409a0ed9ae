// Make sure a Chromium exists before the browser tests run: find one, or install Debian's
// `chromium` when apt-get is usable as root, or stop with a message saying how to get one.
import { execSync } from 'node:child_process';
import { findChromium } from './chromium.mjs';

const found = findChromium();
if (found) process.exit(0);

if (process.env.CHROMIUM_PATH) {
  console.error(`CHROMIUM_PATH is set to ${process.env.CHROMIUM_PATH}, but no file is there.`);
  process.exit(1);
}

const isRoot = typeof process.getuid === 'function' && process.getuid() === 0;
let hasApt = false;
try {
  execSync('command -v apt-get', { stdio: 'ignore' });
  hasApt = true;
} catch {}

if (isRoot && hasApt) {
  console.log('No Chromium found: installing Debian\'s "chromium" package with apt-get (one time)...');
  execSync('apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium', {
    stdio: 'inherit',
    shell: '/bin/sh',
  });
  if (findChromium()) process.exit(0);
}

console.error(
  [
    'The browser tests need Chromium or Chrome, and none was found.',
    'Install one (Debian/Ubuntu: sudo apt-get install chromium; macOS/Windows: install Google Chrome),',
    'or point CHROMIUM_PATH at its executable, then run npm test again.',
  ].join('\n'),
);
process.exit(1);
