/**
 * Server-side browser commands for tests/perf: a Chrome trace (CDP Tracing, the bench's
 * devtools.timeline category) of what the page laid out between two user-timing marks made in
 * the test, so a test can count layout work (objects laid out, whole-document layouts) the way
 * scripts/bench-update.mjs does, without timing anything.
 */
import type { BrowserCommand } from 'vitest/node';

interface Ctx {
  page: import('playwright').Page;
}

interface TraceEvent {
  name: string;
  ph: string;
  ts: number;
  dur?: number;
  pid: number;
  tid: number;
  args?: { beginData?: { dirtyObjects?: number; totalObjects?: number; partialLayout?: boolean } };
}

/** One Layout event: how many objects it laid out, of how many, and whether from a subtree root. */
export interface TracedLayout {
  dirtyObjects: number;
  totalObjects: number;
  partial: boolean;
}

let session: import('playwright').CDPSession | null = null;

/** Start tracing the page (the test then marks `layout:start` and `layout:end` itself). */
const traceLayoutStart: BrowserCommand<[]> = async (context) => {
  const { page } = context as unknown as Ctx;
  session = await page.context().newCDPSession(page);
  await session.send('Tracing.start', {
    traceConfig: { includedCategories: ['devtools.timeline', 'blink.user_timing'] },
    transferMode: 'ReportEvents',
  });
};

/** Stop tracing; the Layout events on the marks' thread between `layout:start` and `layout:end`. */
const traceLayoutStop: BrowserCommand<[]> = async () => {
  const s = session;
  if (!s) throw new Error('traceLayoutStart was not called');
  session = null;
  const events: TraceEvent[] = [];
  // Playwright types the events as string maps; they are Chrome's trace event objects
  s.on('Tracing.dataCollected', (d) => {
    for (const e of d.value) events.push(e as unknown as TraceEvent);
  });
  const done = new Promise<void>((resolve) => s.once('Tracing.tracingComplete', () => resolve()));
  await s.send('Tracing.end');
  await done;
  await s.detach();
  const a = events.find((e) => e.name === 'layout:start');
  const b = events.find((e) => e.name === 'layout:end');
  if (!a || !b) throw new Error('the trace has no layout:start / layout:end marks');
  return events
    .filter((e) => e.name === 'Layout' && e.ph === 'X' && e.pid === a.pid && e.tid === a.tid)
    .filter((e) => e.ts >= a.ts && e.ts <= b.ts)
    .map(
      (e): TracedLayout => ({
        dirtyObjects: e.args?.beginData?.dirtyObjects ?? 0,
        totalObjects: e.args?.beginData?.totalObjects ?? 0,
        partial: e.args?.beginData?.partialLayout === true,
      }),
    );
};

export const traceCommands = { traceLayoutStart, traceLayoutStop };

declare module 'vitest/browser' {
  interface BrowserCommands {
    traceLayoutStart(): Promise<void>;
    traceLayoutStop(): Promise<TracedLayout[]>;
  }
}
