/**
 * The curvature overlays' link keys (docs/links.md): `comb`, `osc`, `bbox` = "0" | "1" and
 * `combScale` = a decimal within COMB_SCALE, read by link.ts's table like every other key and
 * written only when they differ from the defaults (links stay short). Pure.
 */
import { quote } from '../core/format';
import { readDecimal } from '../core/number';
import type { Parsed } from '../core/parsed';
import { anyOverlay, COMB_SCALE, type DerivOverlays, NO_OVERLAYS, withOverlays } from '../derivatives/overlays';
import { linkNumber } from './splineLink';

const ok = <T>(value: T): Parsed<T> => ({ ok: true, value });
const flag = (value: string, key: string): Parsed<boolean> =>
  value === '1'
    ? ok(true)
    : value === '0'
      ? ok(false)
      : { ok: false, errors: [`${key} must be 0 or 1, not ${quote(value)}.`] };

/** The overlay keys' readers, for link.ts's table. */
export const OVERLAY_READERS = {
  comb: flag,
  osc: flag,
  bbox: flag,
  combScale: (value: string, key: string): Parsed<number> => {
    const r = readDecimal(value, COMB_SCALE);
    return r.ok ? r : { ok: false, errors: r.errors.map((e) => `${key}: ${e}.`) };
  },
} as const;

/** What the overlay keys of a link read to (each absent when the link does not give it). */
export interface OverlayFields {
  readonly comb?: boolean;
  readonly osc?: boolean;
  readonly bbox?: boolean;
  readonly combScale?: number;
}

/** The overlays a link's keys give, or undefined when it gives none of them. */
export function overlaysOfFields(f: OverlayFields): DerivOverlays | undefined {
  if (f.comb === undefined && f.osc === undefined && f.bbox === undefined && f.combScale === undefined)
    return undefined;
  return withOverlays(NO_OVERLAYS, {
    ...(f.comb !== undefined ? { comb: f.comb } : {}),
    ...(f.osc !== undefined ? { osc: f.osc } : {}),
    ...(f.bbox !== undefined ? { bbox: f.bbox } : {}),
    ...(f.combScale !== undefined ? { combScale: f.combScale } : {}),
  });
}

/** The keys a link writes for `o` (none for the defaults). */
export function writeOverlayKeys(o: DerivOverlays | undefined): string[] {
  if (!o) return [];
  const parts: string[] = [];
  if (o.comb) parts.push('comb=1');
  if (o.combScale !== COMB_SCALE.initial) parts.push(`combScale=${linkNumber(o.combScale)}`);
  if (o.osc) parts.push('osc=1');
  if (o.bbox) parts.push('bbox=1');
  return parts;
}

/** Does a link with overlays `o` open the Derivatives workspace (where their toggles are)? */
export const overlaysOpenDerivatives = (o: DerivOverlays | undefined): boolean => o !== undefined && anyOverlay(o);

/** Would a link write any overlay key for `o` (something on, or a scale not the default)? */
export const anyOverlayKey = (o: DerivOverlays): boolean => writeOverlayKeys(o).length > 0;
