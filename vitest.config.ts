import { playwright } from '@vitest/browser-playwright';
import { defineConfig } from 'vitest/config';
import { CHROMIUM_ARGS, findChromium } from './scripts/chromium.mjs';
import { inputCommands } from './tests/browser/commands.ts';

// Two projects: pure maths/model in node, and everything GL/DOM in a real headless Chromium.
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
        test: {
          name: 'browser',
          include: ['tests/browser/**/*.test.ts'],
          testTimeout: 20_000,
          browser: {
            enabled: true,
            headless: true,
            screenshotFailures: false,
            provider: playwright({
              launchOptions: { executablePath: findChromium(), args: CHROMIUM_ARGS },
            }),
            instances: [{ browser: 'chromium', viewport: { width: 1280, height: 800 } }],
            commands: inputCommands,
          },
        },
      },
    ],
  },
});
