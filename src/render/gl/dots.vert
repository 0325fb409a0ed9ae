#version 300 es
// The equal-t and equal-distance dots (docs/derivatives.md), evaluated here from the curve's own
// data: the segment texture curve.vert reads (texel 2i = p0.xy p1.xy, 2i+1 = p'0.xy p'1.xy) and
// the same u_basis, at parameter values that arrive as ONE small uniform array, u_params:
// floats 0 .. MAX_DOTS-1 are the equal-t values, MAX_DOTS .. 2*MAX_DOTS-1 the equal-distance
// ones (u in [0, n]: segment floor(u), t = u - floor(u); the last segment at u = n). No vertex
// buffer: six vertices (two triangles) per dot, gl_VertexID / 6 is the dot, the equal-t set
// first so the equal-distance dots paint over them.
//   p(t) = [t^3 t^2 t 1] * M * G
precision highp float;
precision highp int;

const int MAX_DOTS = 64;      // per set (dotsOptions.ts DOTS_MAX)
const int ROW_TEXELS = 256;   // texels per row of u_geometry (floatTexture.ts)
uniform vec4 u_params[MAX_DOTS / 2]; // 2 * MAX_DOTS floats, four to a vector (32 vectors)
uniform int u_count;          // dots per set
uniform int u_segmentCount;   // segments in u_geometry
uniform mat4 u_basis;         // M, uploaded with transpose = true (the slide's matrix)
uniform highp sampler2D u_geometry;
uniform vec4 u_worldToClip;   // clip = world * xy + zw
uniform vec2 u_viewportPx;    // device pixels
uniform vec4 u_colorT;        // straight RGBA of the equal-t dots
uniform vec4 u_colorS;        // ... of the equal-distance dots
uniform vec3 u_sizePx;        // radius of an equal-t dot, of an equal-distance dot, white outline (device px)

out vec2 v_local;             // device px from the dot's centre
out vec2 v_point;             // p(u), world: captured by transform feedback in the tests
flat out vec4 v_color;
flat out vec2 v_shape;        // radius, outline (device px)

vec4 geometryTexel(int texel) {
  return texelFetch(u_geometry, ivec2(texel % ROW_TEXELS, texel / ROW_TEXELS), 0);
}

float param(int i) {
  vec4 v = u_params[i >> 2];
  int c = i & 3;
  return c == 0 ? v.x : (c == 1 ? v.y : (c == 2 ? v.z : v.w));
}

void main() {
  int dotIndex = gl_VertexID / 6;
  int vertex = gl_VertexID - dotIndex * 6;
  int set = dotIndex >= u_count ? 1 : 0;
  int k = dotIndex - set * u_count;
  float u = param(set * MAX_DOTS + k);
  int segment = clamp(int(floor(u)), 0, max(u_segmentCount - 1, 0));
  float t = clamp(u - float(segment), 0.0, 1.0);
  vec4 points = geometryTexel(2 * segment);
  vec4 tangents = geometryTexel(2 * segment + 1);
  mat4x2 geometry = mat4x2(points.xy, points.zw, tangents.xy, tangents.zw);
  vec4 T = vec4(t * t * t, t * t, t, 1.0);
  vec2 p = geometry * (T * u_basis);

  float radius = set == 0 ? u_sizePx.x : u_sizePx.y;
  float reach = radius + u_sizePx.z + 1.5; // the outline and the anti-aliased fringe
  // The quad's corners 0..3 (x = bit 0, y = bit 1) as triangles (0, 1, 2) and (2, 1, 3).
  int quadCorner = vertex < 3 ? vertex : (vertex == 3 ? 2 : (vertex == 4 ? 1 : 3));
  vec2 corner = vec2(float(quadCorner & 1), float(quadCorner >> 1)) * 2.0 - 1.0;
  vec2 local = corner * reach;
  vec2 centre = p * u_worldToClip.xy + u_worldToClip.zw;
  gl_Position = vec4(centre + local / (u_viewportPx * 0.5), 0.0, 1.0);
  v_local = local;
  v_point = p;
  v_color = set == 0 ? u_colorT : u_colorS;
  v_shape = vec2(radius, u_sizePx.z);
}
