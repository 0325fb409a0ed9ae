/** Narrow a nullable (e.g. a GL handle) or throw with a message saying what was missing. */
export function must<T>(x: T | null | undefined, what: string): T {
  if (x === null || x === undefined) throw new Error(`Hermite Lab: ${what}`);
  return x;
}
