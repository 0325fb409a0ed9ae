/**
 * The embed's postMessage interface, pure: what a parent page may ask and what the embed answers.
 * Requests are plain objects `{ hermiteLab: 1, type, id?, … }` with exactly the keys their type
 * allows; a scene travels as a link in the link grammar (`src/model/io/link.ts` reads it, so a
 * message and a link are refused for the same reasons). Anything else reads as `ignore`: the
 * embed does not answer it at all. docs/embedding.md documents it.
 */
import { COURSE } from '../lessons/lecture';
import { type LinkState, parseLink } from './link';
import { MAX_NUMBERED_STEP, stepOfKey } from './stepKey';

/** A request's id, echoed in the answer: a short string or a safe integer. */
export type MessageId = string | number;

/** Longest id string accepted. */
export const MAX_ID_LENGTH = 64;

/** What a parent may ask. */
export type EmbedRequest =
  | { readonly type: 'setScene'; readonly id: MessageId | null; readonly link: LinkState }
  /** `step`: the app's step number, read from the message's step id or old number (stepKey.ts). */
  | { readonly type: 'setStep'; readonly id: MessageId | null; readonly step: number }
  | { readonly type: 'getScene'; readonly id: MessageId | null }
  | { readonly type: 'getExercise'; readonly id: MessageId | null };

/** How a message reads: a request, a well-shaped request that is refused (answered with an error), or nothing. */
export type ReadMessage =
  | { readonly kind: 'request'; readonly request: EmbedRequest }
  | { readonly kind: 'refuse'; readonly id: MessageId | null; readonly errors: readonly string[] }
  | { readonly kind: 'ignore' };

/** What the embed answers (and posts, unasked, when a verdict is shown: `exercise`). */
export type EmbedReply =
  | { readonly hermiteLab: 1; readonly type: 'scene'; readonly id: MessageId | null; readonly link: string }
  | {
      readonly hermiteLab: 1;
      readonly type: 'exercise';
      readonly id: MessageId | null;
      readonly exercise: string | null;
      readonly pass: boolean | null;
      readonly message: string | null;
    }
  | { readonly hermiteLab: 1; readonly type: 'error'; readonly id: MessageId | null; readonly errors: string[] };

const IGNORE: ReadMessage = { kind: 'ignore' };

/** The keys each request type may carry besides `hermiteLab`, `type` and `id`. */
const EXTRA_KEYS = {
  setScene: ['link'],
  setStep: ['step'],
  getScene: [],
  getExercise: [],
} as const satisfies Record<EmbedRequest['type'], readonly string[]>;
type RequestType = keyof typeof EXTRA_KEYS;

const isRequestType = (t: unknown): t is RequestType => typeof t === 'string' && Object.hasOwn(EXTRA_KEYS, t);

/** A plain object (not an array, not a class instance, no getters are run: own data keys only). */
function plainRecord(data: unknown): Record<string, unknown> | null {
  if (typeof data !== 'object' || data === null || Array.isArray(data)) return null;
  const proto: unknown = Object.getPrototypeOf(data);
  if (proto !== Object.prototype && proto !== null) return null;
  // No prototype and defineProperty: an own "__proto__" key stays a key the shape check sees
  // (plain assignment would run Object.prototype's setter and hide it).
  const out: Record<string, unknown> = Object.create(null);
  for (const key of Reflect.ownKeys(data)) {
    if (typeof key !== 'string') return null;
    const d = Object.getOwnPropertyDescriptor(data, key);
    if (!d || !('value' in d)) return null;
    Object.defineProperty(out, key, { value: d.value, enumerable: true, writable: true, configurable: true });
  }
  return out;
}

/**
 * Messages whose data is larger than this (as JSON) are not read. Room for a setScene whose link
 * is twice too long (4 000 characters, MAX_LINK_LENGTH is 2 000) with a long id and some
 * escapes, so a link that is too long gets its error (the link's sentence), never silence.
 */
export const MAX_MESSAGE_CHARS = 8192;

/** Messages kept while the embed starts (from its parent only); a further request is refused. */
export const EARLY_LIMIT = 64;

/**
 * Whether a message is too large (or of a shape none of ours has) to read, decided from its
 * shape first so a 50 MB value is never stringified: ours are plain objects of a few keys whose
 * values are primitives. Never throws.
 */
export function messageTooLarge(data: unknown): boolean {
  if (typeof data !== 'object' || data === null || Array.isArray(data)) return true;
  let keys: (string | symbol)[];
  try {
    keys = Reflect.ownKeys(data);
  } catch {
    return true; // a revoked proxy
  }
  if (keys.length > 8) return true;
  let chars = 2;
  for (const key of keys) {
    if (typeof key !== 'string') return true;
    const d = Object.getOwnPropertyDescriptor(data, key);
    if (!d || !('value' in d)) return true; // getters are never run
    const v: unknown = d.value;
    chars += key.length + 4;
    if (typeof v === 'string') chars += v.length + 2;
    else if (typeof v === 'number' || typeof v === 'boolean' || v === null || v === undefined) chars += 24;
    else return true; // nested values: no request of ours has them
    if (chars > MAX_MESSAGE_CHARS) return true;
  }
  return false;
}

const readId = (v: unknown): MessageId | null | undefined => {
  if (v === undefined) return null;
  if (typeof v === 'string' && v.length <= MAX_ID_LENGTH) return v;
  if (typeof v === 'number' && Number.isSafeInteger(v)) return v;
  return undefined; // a bad id: the message is ignored
};

/** Read a received message's data. Never throws. */
export function readMessage(data: unknown): ReadMessage {
  const m = plainRecord(data);
  if (m?.hermiteLab !== 1 || !isRequestType(m.type)) return IGNORE;
  const type = m.type;
  const allowed: readonly string[] = ['hermiteLab', 'type', 'id', ...EXTRA_KEYS[type]];
  const keys = Object.keys(m);
  if (keys.length > allowed.length || keys.some((k) => !allowed.includes(k))) return IGNORE;
  const id = readId(m.id);
  if (id === undefined) return IGNORE;
  switch (type) {
    case 'setScene': {
      const link = m.link;
      if (typeof link !== 'string') return IGNORE;
      // a link too long is refused by parseLink with its sentence (the length, the limit)
      const r = parseLink(link);
      return r.ok
        ? { kind: 'request', request: { type, id, link: r.value } }
        : { kind: 'refuse', id, errors: r.errors };
    }
    case 'setStep': {
      // A step's id, as links write it (`'matrix-form'`), or the seed lecture's number 0 … 8 as
      // messages carried before steps had ids. Any other string is not a request (as before).
      const step = m.step;
      const named = typeof step === 'string' && COURSE.numbers.has(step);
      if (!named && (typeof step !== 'number' || !Number.isInteger(step))) return IGNORE;
      if (typeof step === 'number' && (step < 0 || step > MAX_NUMBERED_STEP))
        return { kind: 'refuse', id, errors: [`step: ${step} is outside 0 … ${MAX_NUMBERED_STEP}.`] };
      const r = stepOfKey(COURSE, undefined, named ? { kind: 'id', id: step } : { kind: 'number', n: Number(step) });
      return r.ok
        ? { kind: 'request', request: { type, id, step: r.value } }
        : { kind: 'refuse', id, errors: r.errors };
    }
    case 'getScene':
    case 'getExercise':
      return { kind: 'request', request: { type, id } };
  }
}

/** The `scene` answer. */
export const sceneReply = (id: MessageId | null, link: string): EmbedReply => ({
  hermiteLab: 1,
  type: 'scene',
  id,
  link,
});

/** The `exercise` answer: the verdict on screen (pass and message null while none is shown). */
export const exerciseReply = (
  id: MessageId | null,
  exercise: string | null,
  verdict: { readonly pass: boolean; readonly message: string } | null,
): EmbedReply => ({
  hermiteLab: 1,
  type: 'exercise',
  id,
  exercise,
  pass: verdict ? verdict.pass : null,
  message: verdict ? verdict.message : null,
});

/** The `error` answer to a well-shaped request that was refused. */
export const errorReply = (id: MessageId | null, errors: readonly string[]): EmbedReply => ({
  hermiteLab: 1,
  type: 'error',
  id,
  errors: [...errors],
});

/**
 * The answer to a request that came while the embed was starting, once EARLY_LIMIT were kept
 * already: refused with an error (the parent can send it again), never dropped in silence. Null
 * for anything that is not a request (no answer, as ever).
 */
export function earlyOverflowReply(data: unknown): EmbedReply | null {
  if (messageTooLarge(data)) return null;
  const r = readMessage(data);
  if (r.kind === 'ignore') return null;
  return errorReply(r.kind === 'refuse' ? r.id : r.request.id, [
    `The embed was still starting and had ${EARLY_LIMIT} messages waiting, so this one was not applied. Send it again once an earlier one is answered.`,
  ]);
}
