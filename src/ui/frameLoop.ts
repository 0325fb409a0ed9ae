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
 * Run `f` once after the next frame has been painted: a task posted from requestAnimationFrame
 * runs after that frame's paint and commit. Hidden pages get no animation frames, so a timer
 * (`fallbackMs`) runs it there instead; whichever comes first wins.
 */
export function afterNextPaint(f: () => void, fallbackMs = 200): void {
  let done = false;
  const once = () => {
    if (done) return;
    done = true;
    clearTimeout(timer);
    f();
  };
  const timer = setTimeout(once, fallbackMs);
  requestAnimationFrame(() => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => {
      channel.port1.close();
      once();
    };
    channel.port2.postMessage(null);
  });
}
