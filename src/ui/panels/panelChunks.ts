/**
 * The side column's panels that are chunks of their own, loaded when first shown (docs/performance.md,
 * "Loaded when opened"): the Derivatives workspace (its panel, plots, overlay controls and their
 * TeX and speech), the Shader workspace (the live shader and its exercise) and the Spline
 * workspace's panel. The opening page (Explore's Hermite workspace) and the Hermite lesson's
 * steps need none of them. Each `import()` here is the only import of its module, so the bundler
 * splits it off with what nothing else on the opening page uses.
 */
import { lazyModule } from '../kit/lazy';

/** The Derivatives workspace's panel (derivativesPanel.ts). */
export const derivativesChunk = lazyModule(() => import('./derivativesPanel'));

/** The Shader workspace: the live vertex shader, its exercise and its fit (shaderWorkspace.ts). */
export const shaderChunk = lazyModule(() => import('./shaderWorkspace'));

/** The Spline workspace's panel (splinePanel.ts). */
export const splineChunk = lazyModule(() => import('./splinePanel'));

/**
 * Load every such chunk now: a test that mounts the app and reads a panel in the same frame it
 * shows it awaits this first (tests/browser/appHarness.ts).
 */
export const loadPanelChunks = (): Promise<unknown> =>
  Promise.all([derivativesChunk.load(), shaderChunk.load(), splineChunk.load()]);
