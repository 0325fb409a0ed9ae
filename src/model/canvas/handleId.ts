/** A handle: knot i's point `ki`, its in-tangent `ki.in` or its out-tangent `ki.out` (a leaf: intents.ts names it). */
export type HandleId = `k${number}` | `k${number}.in` | `k${number}.out`;
