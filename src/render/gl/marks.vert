#version 300 es
// Flat 2D marks (handles, arrows, the moving point) as quads with a signed-distance fragment
// shader, all in ONE non-instanced draw of MARK_VERTS vertices per mark: gl_VertexID / MARK_VERTS
// is the mark (SwiftShader charges ~40 µs per instance, so no instancing). Up to UNIFORM_MARKS
// marks come from a uniform array (u_marks[3i .. 3i+2], no upload to any buffer: the lecture's
// handful of marks per drag frame); more come from two data textures (any number: a spline's
// handles for every knot; floatTexture.ts uploads only the texels that changed). Per mark:
//   ends   a.xy, b.xy      world end points (a == b for a disc)         u_ends texels 2i, 2i+1
//   color  rgba            straight colour                              u_style texel 2i
//   shape  radius, head, ring, inset   device px: half-width, arrow-head length (0 = no head),
//                          white outline width, and how far the b end is pulled back toward a.
//                                                                        u_style texel 2i+1
// The cover of a mark (what is shaded; the fragment shader decides the pixels): a disc or a
// short arrow gets one quad around its whole reach (vertices 0–5; 6–14 collapse to a point). A
// longer arrow is covered by three pieces that meet edge to edge at shared vertices, so no pixel
// is shaded twice or missed: a rectangle as narrow as the shaft (0–5), a trapezoid widening to
// the head (6–11) and the head triangle grown by its outline and fringe (12–14). SwiftShader pays
// per shaded pixel: the one quad as wide as the head cost an ~84 px arrow ~2.8× the pixels
// (docs/performance.md, the import section).
precision highp float;
precision highp int;

const int UNIFORM_MARKS = 64;  // 192 vectors: within WebGL2's minimum of 256 vertex uniform vectors
const int ROW_TEXELS = 256;    // texels per row of the data textures (floatTexture.ts)
const int MARK_VERTS = 15;     // vertices per mark (must match MARK_VERTICES in marksRenderer.ts)
const float PAD_PX = 1.5;      // past the outline: the 0.5 px anti-aliased fringe and 1 px to spare
uniform vec4 u_marks[UNIFORM_MARKS * 3];
uniform bool u_fromTexture;  // true: u_ends / u_style; false: u_marks
uniform highp sampler2D u_ends;  // RG32F: a, b (world)
uniform highp sampler2D u_style; // RGBA32F: colour, shape
uniform vec4 u_worldToClip;  // clip = world * xy + zw
uniform vec2 u_viewportPx;   // device pixels

out vec2 v_local;            // device px in the mark's frame: x along a→b from a, y across
flat out vec4 v_color;
flat out vec4 v_shape;       // radius, head, ring, length (device px)

ivec2 texelAt(int texel) {
  return ivec2(texel % ROW_TEXELS, texel / ROW_TEXELS);
}

vec2 toPx(vec2 world) {
  return ((world * u_worldToClip.xy + u_worldToClip.zw) * 0.5 + 0.5) * u_viewportPx;
}

/** Corner `c` (0..3: x = bit 0, y = bit 1) of the quad with corners p00, p10, p01, p11. */
vec2 quadAt(int c, vec2 p00, vec2 p10, vec2 p01, vec2 p11) {
  return c == 0 ? p00 : (c == 1 ? p10 : (c == 2 ? p01 : p11));
}

void main() {
  int mark = gl_VertexID / MARK_VERTS;
  int vertex = gl_VertexID - mark * MARK_VERTS;
  // A quad's corners 0..3 as triangles (0, 1, 2) and (2, 1, 3); piece 0, 1 or 2 (see the top).
  int piece = vertex < 6 ? 0 : (vertex < 12 ? 1 : 2);
  int v = vertex - 6 * piece;
  int quadCorner = v < 3 ? v : (v == 3 ? 2 : (v == 4 ? 1 : 3));
  vec4 ends;
  vec4 color;
  vec4 shape;
  if (u_fromTexture) {
    ends = vec4(texelFetch(u_ends, texelAt(2 * mark), 0).xy, texelFetch(u_ends, texelAt(2 * mark + 1), 0).xy);
    color = texelFetch(u_style, texelAt(2 * mark), 0);
    shape = texelFetch(u_style, texelAt(2 * mark + 1), 0);
  } else {
    int i = min(mark, UNIFORM_MARKS - 1) * 3;
    ends = u_marks[i];
    color = u_marks[i + 1];
    shape = u_marks[i + 2];
  }
  vec2 a = toPx(ends.xy);
  vec2 b = toPx(ends.zw);
  vec2 d = b - a;
  float len = length(d);
  vec2 along = len > 1e-3 ? d / len : vec2(1.0, 0.0);
  len = max(len - shape.w, 0.0);
  vec2 across = vec2(-along.y, along.x);
  float r = shape.x;
  float ring = shape.z;
  float reach = r + ring + max(shape.y * 0.6, 0.0) + PAD_PX;

  // The head as marks.frag draws it: tip (len, 0), base corners (len − head, ±hw); grown by
  // `grow` on every side it is the same triangle scaled about its incentre (ix, 0), inradius rho.
  float head = min(shape.y, len);
  float hw = max(head * 0.55, r * 1.8);
  float side = sqrt(head * head + hw * hw);
  float ix = len - head * side / (hw + side);
  float rho = head * hw / (hw + side);
  float grow = ring + PAD_PX;
  float scale = (rho + grow) / max(rho, 1e-6);
  vec2 tip = vec2(ix + scale * head * side / (hw + side), 0.0);
  vec2 base = vec2(ix - scale * (head - head * side / (hw + side)), scale * hw);
  float shaftReach = r + ring + PAD_PX;
  // The shaft's capsule (to len − 0.8 head, within r + ring + ½ of it) must lie in the pieces: its
  // round end inside the grown head, the trapezoid long and wide enough.
  float shaftEnd = max(len - head * 0.8, 0.0);
  bool split = head > 0.0 && rho > 1e-3 && base.x > -shaftReach && base.y >= shaftReach &&
    (len - shaftEnd) * hw / side + grow >= r + ring + 0.5;
  float taper = max(base.x - (base.y - shaftReach), -shaftReach); // where the trapezoid starts

  vec2 local;
  if (!split) {
    // One quad around the whole reach; pieces 1 and 2 collapse onto a.
    local = piece == 0
      ? quadAt(quadCorner, vec2(-reach), vec2(len + reach, -reach), vec2(-reach, reach), vec2(len + reach, reach))
      : vec2(0.0);
  } else if (piece == 0) {
    local = quadAt(quadCorner, vec2(-shaftReach), vec2(taper, -shaftReach), vec2(-shaftReach, shaftReach),
      vec2(taper, shaftReach));
  } else if (piece == 1) {
    local = quadAt(quadCorner, vec2(taper, -shaftReach), vec2(base.x, -base.y), vec2(taper, shaftReach), base);
  } else {
    local = v == 0 ? vec2(base.x, -base.y) : (v == 1 ? base : tip);
  }
  vec2 px = a + along * local.x + across * local.y;
  gl_Position = vec4(px / u_viewportPx * 2.0 - 1.0, 0.0, 1.0);
  v_local = local;
  v_color = color;
  v_shape = vec4(shape.xyz, len);
}
