import { playwright } from '@vitest/browser-playwright';
import { defineConfig } from 'vitest/config';
import { CHROMIUM_ARGS, findChromium } from './scripts/chromium.mjs';
import { glslCommentsPlugin } from './scripts/glslComments.ts';
import { texTablePlugin } from './scripts/texTable.ts';
import { inputCommands } from './tests/browser/commands.ts';
import { traceCommands } from './tests/perf/traceCommands.ts';

/** A real headless Chromium (the tests' flags: WebGL2 on SwiftShader), one per browser project. */
const chromium = () => ({
  enabled: true,
  headless: true,
  screenshotFailures: false,
  provider: playwright({ launchOptions: { executablePath: findChromium(), args: CHROMIUM_ARGS } }),
  instances: [{ browser: 'chromium' as const, viewport: { width: 1280, height: 800 } }],
  commands: inputCommands,
});

// Pure maths/model in node, everything GL/DOM in a real headless Chromium, and the same split for
// tests/perf (byte counts, allocation, memo identity: what keeps a frame cheap, not what it shows).
// No project asserts wall-clock timings; those are bench rows (scripts/bench.mjs).
export default defineConfig({
  // Pre-bundled up front, so Vite does not reload the test page mid-run when it discovers them.
  optimizeDeps: { include: ['katex', 'axe-core', 'fast-check'] },
  test: {
    projects: [
      {
        test: {
          name: 'unit',
          include: ['tests/unit/**/*.test.ts'],
          environment: 'node',
          // The 10 000-case properties take ~3 s alone and over 5 s (the default) while the browser
          // projects share the 2 cores.
          testTimeout: 30_000,
        },
      },
      {
        test: {
          name: 'perf',
          include: ['tests/perf/**/*.test.ts'],
          exclude: ['tests/perf/**/*.browser.test.ts'],
          environment: 'node',
          testTimeout: 30_000,
        },
      },
      {
        test: {
          name: 'e2e',
          include: ['tests/e2e/**/*.test.ts'],
          environment: 'node',
          globalSetup: ['tests/e2e/buildOnce.ts'],
          testTimeout: 60_000,
          hookTimeout: 120_000,
          fileParallelism: false,
        },
      },
      {
        // the build's table of typeset maths and its comment-free shaders, as the app is built (vite.config.ts)
        plugins: [glslCommentsPlugin(), texTablePlugin()],
        test: { name: 'browser', include: ['tests/browser/**/*.test.ts'], testTimeout: 60_000, browser: chromium() },
      },
      {
        plugins: [glslCommentsPlugin(), texTablePlugin()],
        test: {
          name: 'perf-browser',
          include: ['tests/perf/**/*.browser.test.ts'],
          testTimeout: 60_000,
          // and a trace of what the page laid out (tests/perf/traceCommands.ts)
          browser: { ...chromium(), commands: { ...inputCommands, ...traceCommands } },
        },
      },
    ],
  },
});
