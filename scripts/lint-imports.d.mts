export function specifiers(text: string): string[];
export function importGraph(root: string): Map<string, string[]>;
export function circles(graph: Map<string, string[]>): string[][];
