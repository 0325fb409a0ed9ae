import type { Browser, BrowserContext, Page } from 'playwright';
export declare function serveBuild(options?: { outDir?: string }): Promise<{ url: string; close(): Promise<void> }>;
export declare function launchChromium(extraArgs?: readonly string[]): Promise<Browser>;
export declare const SOFTWARE_COMPOSITING: readonly string[];
export declare const BENCH_VIEWPORT: { width: number; height: number };
export declare function benchContext(browser: Browser): Promise<BrowserContext>;
export interface AppReadyOptions {
  typeset?: boolean;
  painted?: boolean;
  timeout?: number;
}
export declare function waitAppReady(page: Page, options?: AppReadyOptions): Promise<unknown>;
export declare function openAppPage(context: BrowserContext, url: string, options?: AppReadyOptions): Promise<Page>;
export interface StartMarks {
  drawn: number;
  onScreen: number;
  inFirstPaint: boolean;
  panels: number;
  glShown: number;
  getContextMs: number;
  phases?: number[];
}
export declare function startMarks(phases?: boolean): StartMarks;
export declare function quantile(xs: readonly number[], q: number): number;
export declare function median(xs: readonly number[]): number;
