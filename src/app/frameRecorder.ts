/**
 * The bench's frame recorder, attached from outside the app (main.ts puts it on the page as
 * `window.hermiteLabRecorder`): it times each drawn frame through the app's and the panels'
 * observer hooks, so neither keeps clocks of its own. Times are performance.now() ms.
 *
 * Allocation convention: one number pushed per series per recorded frame; nothing while idle.
 */
// Types only: main.ts is the boot chunk, and the panels belong to the app's chunk (compose.ts).
import type { App } from './compose';

/** Per-frame timings recorded for the bench. */
export interface FrameRecord {
  /** Whole frames: the canvas's draw calls, the panels, then (when asked) the GPU sync. */
  readonly frameMs: number[];
  readonly panelsMs: number[];
  /** The canvas's draw calls, and the sync's wait for their raster when asked. */
  readonly drawMs: number[];
  /** Summed ms per panel part (ui/panels/panels.ts PANEL_PARTS) over the recorded frames. */
  readonly partsMs: number[];
}

/** Starts and stops recording an app's frames. */
export interface FrameRecorder {
  /**
   * Record per-frame timings until `stop`; with `syncGpu` each frame ends in a 1-pixel readback
   * of the canvas on screen (App.sync) so draw time includes rasterisation, for both renderers.
   */
  start(syncGpu: boolean): void;
  stop(): FrameRecord;
}

/** A recorder for `app` (idle until `start`). */
export function attachFrameRecorder(app: App): FrameRecorder {
  let record: FrameRecord | null = null;
  let sync = false;
  let t0 = 0;
  let tDraw = 0;
  let t1 = 0;
  let partAt = 0;
  // This frame's panel parts (room for more than PANEL_PARTS has), added to the record only when
  // the frame is drawn.
  const parts = new Float64Array(16);
  let partCount = 0;
  const frames = {
    frameStart() {
      t0 = performance.now();
      parts.fill(0);
    },
    drawIssued() {
      tDraw = performance.now();
    },
    panelsDone() {
      t1 = performance.now();
    },
    frameDrawn() {
      if (!record) return;
      if (sync) app.sync();
      const t2 = performance.now();
      record.frameMs.push(t2 - t0);
      record.panelsMs.push(t1 - tDraw);
      record.drawMs.push(tDraw - t0 + (t2 - t1));
      for (let i = 0; i < partCount; i++) record.partsMs[i] = (record.partsMs[i] ?? 0) + (parts[i] ?? 0);
    },
  };
  const panels = {
    part(part: number) {
      const now = performance.now();
      if (part > 0 && part <= parts.length) {
        parts[part - 1] = now - partAt;
        partCount = Math.max(partCount, part);
      }
      partAt = now;
    },
  };
  return {
    start(syncGpu) {
      record = { frameMs: [], panelsMs: [], drawMs: [], partsMs: [] };
      sync = syncGpu;
      app.observe(frames);
      app.panels.observe(panels);
    },
    stop() {
      const r = record ?? { frameMs: [], panelsMs: [], drawMs: [], partsMs: [] };
      record = null;
      app.observe(null);
      app.panels.observe(null);
      return r;
    },
  };
}
