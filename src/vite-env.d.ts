/// <reference types="vite/client" />

/** Explore's fixed maths typeset at build time, by texKey (scripts/texTable.ts). */
declare module 'virtual:tex-table' {
  const table: Readonly<Record<string, string>>;
  export default table;
  /** The keys of the lessons' table (virtual:tex-table-lessons), a chunk of its own. */
  export const lessonKeys: readonly string[];
}

/** The lesson steps' maths Explore's table lacks, typeset at build time (scripts/texTable.ts). */
declare module 'virtual:tex-table-lessons' {
  const table: Readonly<Record<string, string>>;
  export default table;
}
