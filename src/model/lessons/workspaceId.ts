/** A workspace's link name (`view=`; docs/links.md); a leaf, so the app state can name one. */
export type WorkspaceId = 'hermite' | 'spline' | 'bases' | 'forms' | 'shader' | 'derivatives';
