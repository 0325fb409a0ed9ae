import type { Browser, BrowserContext, Page } from 'playwright';
export declare function serveBuild(options?: { outDir?: string }): Promise<{ url: string; close(): Promise<void> }>;
export declare function launchChromium(extraArgs?: string[]): Promise<Browser>;
export declare const BENCH_VIEWPORT: { width: number; height: number };
export declare function benchContext(browser: Browser): Promise<BrowserContext>;
export declare function waitAppReady(page: Page, options?: { typeset?: boolean }): Promise<unknown>;
export declare function openAppPage(context: BrowserContext, url: string, options?: { typeset?: boolean }): Promise<Page>;
