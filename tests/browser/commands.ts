/**
 * Server-side browser commands: real input through Playwright (mouse) and the Chrome DevTools
 * Protocol (touch), so the app receives genuine pointer events, not synthetic ones. Points are in
 * CSS px of the test iframe's viewport; they are mapped through the iframe's on-page box.
 */
import type { BrowserCommand } from 'vitest/node';

type Pt = readonly [number, number];

interface Ctx {
  page: import('playwright').Page;
  frame(): Promise<import('playwright').Frame>;
}

async function toPage(ctx: Ctx, points: readonly Pt[]): Promise<Pt[]> {
  const frame = await ctx.frame();
  const el = await frame.frameElement();
  const box = await el.boundingBox();
  const inner = await frame.evaluate(() => [window.innerWidth, window.innerHeight] as const);
  if (!box) throw new Error('test iframe has no box');
  const sx = box.width / inner[0];
  const sy = box.height / inner[1];
  return points.map(([x, y]) => [box.x + x * sx, box.y + y * sy] as const);
}

/** Press at the first point, move through the rest (in `steps` moves each), release. */
const mouseDrag: BrowserCommand<[points: Pt[], steps?: number]> = async (context, points, steps = 8) => {
  const ctx = context as unknown as Ctx;
  const pts = await toPage(ctx, points);
  const [first, ...rest] = pts;
  if (!first) return;
  await ctx.page.mouse.move(first[0], first[1]);
  await ctx.page.mouse.down();
  for (const p of rest) await ctx.page.mouse.move(p[0], p[1], { steps });
  await ctx.page.mouse.up();
};

/** The same with one finger, through CDP touch events. */
const touchDrag: BrowserCommand<[points: Pt[], steps?: number]> = async (context, points, steps = 8) => {
  const ctx = context as unknown as Ctx;
  const pts = await toPage(ctx, points);
  const cdp = await ctx.page.context().newCDPSession(ctx.page);
  const send = (type: 'touchStart' | 'touchMove' | 'touchEnd', p?: Pt) =>
    cdp.send('Input.dispatchTouchEvent', { type, touchPoints: p ? [{ x: p[0], y: p[1], id: 1 }] : [] });
  const [first, ...rest] = pts;
  if (!first) return;
  await send('touchStart', first);
  let prev = first;
  for (const p of rest) {
    for (let i = 1; i <= steps; i++) {
      await send('touchMove', [prev[0] + ((p[0] - prev[0]) * i) / steps, prev[1] + ((p[1] - prev[1]) * i) / steps]);
    }
    prev = p;
  }
  await send('touchEnd');
  await cdp.detach();
};

/** Turn the mouse wheel over a point (deltaY > 0 scrolls down, i.e. zooms out). */
const mouseWheel: BrowserCommand<[point: Pt, deltaY: number]> = async (context, point, deltaY) => {
  const ctx = context as unknown as Ctx;
  const [p] = await toPage(ctx, [point]);
  if (!p) return;
  await ctx.page.mouse.move(p[0], p[1]);
  await ctx.page.mouse.wheel(0, deltaY);
};

/** Two fingers about `center`, from `d0` to `d1` px apart (horizontally), through CDP touch. */
const pinch: BrowserCommand<[center: Pt, d0: number, d1: number, steps?: number]> = async (
  context,
  center,
  d0,
  d1,
  steps = 8,
) => {
  const ctx = context as unknown as Ctx;
  const [c] = await toPage(ctx, [center]);
  if (!c) return;
  const cdp = await ctx.page.context().newCDPSession(ctx.page);
  const at = (d: number) => [
    { x: c[0] - d / 2, y: c[1], id: 1 },
    { x: c[0] + d / 2, y: c[1], id: 2 },
  ];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(d0) });
  for (let i = 1; i <= steps; i++)
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(d0 + ((d1 - d0) * i) / steps) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await cdp.detach();
};

export const inputCommands = { mouseDrag, touchDrag, mouseWheel, pinch };

declare module 'vitest/browser' {
  interface BrowserCommands {
    mouseDrag(points: Pt[], steps?: number): Promise<void>;
    touchDrag(points: Pt[], steps?: number): Promise<void>;
    mouseWheel(point: Pt, deltaY: number): Promise<void>;
    pinch(center: Pt, d0: number, d1: number, steps?: number): Promise<void>;
  }
}
