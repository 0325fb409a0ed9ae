/// <reference types="vite/client" />

/** The app's fixed maths typeset at build time, by texKey (scripts/texTable.ts). */
declare module 'virtual:tex-table' {
  const table: Readonly<Record<string, string>>;
  export default table;
}
