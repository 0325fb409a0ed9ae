#version 300 es
// Flat 2D marks (handles, arrows, the moving point) as quads with a signed-distance fragment
// shader, all in ONE non-instanced draw of six vertices (two triangles) per mark: gl_VertexID / 6
// is the mark (SwiftShader charges ~40 µs per instance, so no instancing). Up to UNIFORM_MARKS
// marks come from a uniform array (u_marks[3i .. 3i+2], no upload to any buffer: the lecture's
// handful of marks per drag frame); more come from two data textures (any number: a spline's
// handles for every knot; floatTexture.ts uploads only the texels that changed). Per mark:
//   ends   a.xy, b.xy      world end points (a == b for a disc)         u_ends texels 2i, 2i+1
//   color  rgba            straight colour                              u_style texel 2i
//   shape  radius, head, ring, inset   device px: half-width, arrow-head length (0 = no head),
//                          white outline width, and how far the b end is pulled back toward a.
//                                                                        u_style texel 2i+1
precision highp float;
precision highp int;

const int UNIFORM_MARKS = 64;  // 192 vectors: within WebGL2's minimum of 256 vertex uniform vectors
const int ROW_TEXELS = 256;    // texels per row of the data textures (floatTexture.ts)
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

void main() {
  int mark = gl_VertexID / 6;
  int vertex = gl_VertexID - mark * 6;
  // The quad's corners 0..3 (x = bit 0, y = bit 1) as triangles (0, 1, 2) and (2, 1, 3).
  int quadCorner = vertex < 3 ? vertex : (vertex == 3 ? 2 : (vertex == 4 ? 1 : 3));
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
  float reach = shape.x + shape.z + max(shape.y * 0.6, 0.0) + 1.5;

  vec2 corner = vec2(float(quadCorner & 1), float(quadCorner >> 1)); // 0..1 square
  vec2 local = vec2(mix(-reach, len + reach, corner.x), mix(-reach, reach, corner.y));
  vec2 px = a + along * local.x + across * local.y;
  gl_Position = vec4(px / u_viewportPx * 2.0 - 1.0, 0.0, 1.0);
  v_local = local;
  v_color = color;
  v_shape = vec4(shape.xyz, len);
}
