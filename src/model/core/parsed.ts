/** A parse result: a value, or the problems found (for the user, in plain words). Readers never throw. */
export type Parsed<T> = { readonly ok: true; readonly value: T } | { readonly ok: false; readonly errors: string[] };
