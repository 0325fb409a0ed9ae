/**
 * Whose hash is in the address? The app writes its own hash (the scene, debounced); anything else
 * there is a link to open or refuse. The app remembers the exact hash it last wrote or read, so a
 * link arriving while an autosave is pending is never mistaken for the app's own (and the app's own
 * stale hash is never re-applied as a link). Pure: the caller passes `location.hash` in.
 */
import { type LinkState, linkHasState, parseLink } from './link';

/** What to do with the hash found in the address. */
export type HashReading =
  /** The hash the app last wrote or already handled: nothing to do. */
  | { readonly kind: 'known' }
  /** An empty hash says nothing about a scene: nothing to open (the next autosave rewrites it). */
  | { readonly kind: 'empty' }
  /** A foreign, valid link: open it before anything overwrites the address. */
  | { readonly kind: 'open'; readonly link: LinkState }
  /** A foreign link that does not parse: refuse it with these reasons, once. */
  | { readonly kind: 'refuse'; readonly errors: readonly string[] };

/** Read `hash` (as `location.hash` reports it) given the hash the app last wrote or handled. */
export function readHash(known: string, hash: string): HashReading {
  if (hash === known) return { kind: 'known' };
  if (!linkHasState(hash)) return { kind: 'empty' };
  const link = parseLink(hash);
  return link.ok ? { kind: 'open', link: link.value } : { kind: 'refuse', errors: link.errors };
}
