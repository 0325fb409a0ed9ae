/**
 * One requestAnimationFrame at a time, and only when something asked for it: `invalidate()`
 * from any number of events coalesces into a single draw on the next frame.
 */

/** A demand-driven frame loop. */
export interface FrameLoop {
  /** Ask for one frame (idempotent until that frame runs). */
  invalidate(): void;
  /** Stop drawing (e.g. while the GL context is lost); `invalidate()` does nothing until start. */
  stop(): void;
  /** Resume and draw once. */
  start(): void;
  /** Frames drawn so far. */
  readonly frames: number;
}

/** Create a loop that calls `frame(now)` once per invalidated animation frame. */
export function createFrameLoop(frame: (now: number) => void): FrameLoop {
  let pending = 0;
  let running = true;
  let frames = 0;
  const tick = (now: number) => {
    pending = 0;
    if (!running) return;
    frames++;
    frame(now);
  };
  return {
    invalidate() {
      if (running && pending === 0) pending = requestAnimationFrame(tick);
    },
    stop() {
      running = false;
      if (pending) cancelAnimationFrame(pending);
      pending = 0;
    },
    start() {
      running = true;
      this.invalidate();
    },
    get frames() {
      return frames;
    },
  };
}

/**
 * Run `f` once the page's first contentful paint has been presented (its Paint Timing entry,
 * which Chrome reports after the frame was shown; at once if it already was). main.ts renders
 * nothing before the first curve frame is drawn (the built index.html's module script is
 * `blocking="render"`), so that first paint has the curve in it. A hidden page (a background tab
 * paints nothing) runs `f` at once; a browser without paint timing, or a paint that never comes,
 * after `fallbackMs`.
 */
export function afterFirstContentfulPaint(f: () => void, fallbackMs = 1500): void {
  let done = false;
  let observer: PerformanceObserver | null = null;
  const once = () => {
    if (done) return;
    done = true;
    clearTimeout(timer);
    observer?.disconnect();
    f();
  };
  const timer = setTimeout(once, fallbackMs);
  if (document.visibilityState === 'hidden' || !PerformanceObserver.supportedEntryTypes?.includes('paint')) {
    once();
    return;
  }
  observer = new PerformanceObserver((list) => {
    if (list.getEntriesByName('first-contentful-paint').length > 0) once();
  });
  observer.observe({ type: 'paint', buffered: true });
}
