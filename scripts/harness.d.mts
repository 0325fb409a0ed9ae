import type { Browser } from 'playwright';
export declare function serveBuild(): Promise<{ url: string; close(): Promise<void> }>;
export declare function launchChromium(extraArgs?: string[]): Promise<Browser>;
