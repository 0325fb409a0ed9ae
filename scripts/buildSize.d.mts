export const SINGLE_FILE_TARGET_BYTES: number;
export const JS_GZIP_TARGET_BYTES: number;
export function gzipBytes(file: string): number;
export function jsChunks(distDir?: string): Record<string, number>;
export function singleFileBytes(file?: string): number;
export type BenchRow = [string, string, string] | [string, string, string, boolean];
export function buildSizeRows(
  loaded: readonly string[],
  paths?: { distDir?: string; singleFile?: string },
): {
  rows: BenchRow[];
  results: {
    singleFileBytes: number;
    jsGzipBytes: number;
    jsGzipBytesAtStart: number;
    chunks: Record<string, number>;
    loadedAtStart: string[];
  };
};
