#version 300 es
// How the curve is drawn: every vertex evaluates the cubic itself, in the lecture's form
//   p(t)  = [t^3 t^2 t 1]  * M * G      with G = [p0 p1 p'0 p'1]^T (one curve segment)
//   p'(t) = [3t^2 2t 1 0]  * M * G
// where M is u_basis (the Hermite matrix, or another basis) and G is the segment's geometry.
// No vertex buffer: gl_VertexID alone says which segment and which t this vertex is, G is
// fetched from a data texture, and the point is extruded sideways along the normal (from the
// analytic derivative p') into a triangle strip of constant width in device pixels.
//
// Layout of the ids: segment i owns ids i*V .. i*V + V - 1, V = u_segmentVerts. Within a
// segment, vertex pair k+1 (local ids 2k+2, 2k+3) is sample k at t = k / u_segments; pair 0 and
// the last pair repeat t = 0 and t = 1, pushed outward along the curve to make round caps
// (overlapping caps are harmless: the strips draw into a max-coverage mask, see
// curveRenderer.ts). With u_bridge = 1 each segment's strip also repeats its first and last
// vertex, so consecutive segments join into one strip through zero-area triangles: the whole
// spline is ONE draw call (software GL charges per instance, not per vertex).
precision highp float;
precision highp int;

uniform mat4 u_basis;        // M, uploaded with transpose = true so u_basis is the slide's matrix
uniform int u_segments;      // strip segments per curve segment; samples = u_segments + 1
uniform int u_bridge;        // 1: repeat each segment's first and last vertex (one strip); 0: not
uniform highp sampler2D u_geometry; // RGBA32F: texel 2i = p0.xy p1.xy, 2i+1 = p'0.xy p'1.xy (world)
uniform vec4 u_worldToClip;  // clip = world * xy + zw
uniform vec2 u_viewportPx;   // drawing buffer size, device pixels
uniform float u_halfWidthPx; // half the stroke width, device pixels

out vec2 v_strokePx;         // (along past the end, across) from the centre line, device pixels
out vec2 v_point;            // p(t), world: captured by transform feedback in the parity tests
out vec2 v_tangent;          // p'(t), world
out float v_t;               // the segment's parameter, for dashes

const float AA_PAD_PX = 1.0; // room for the anti-aliased fringe outside the nominal width
const int ROW_TEXELS = 256;  // texels per row of u_geometry (floatTexture.ts)

vec4 geometryTexel(int texel) {
  return texelFetch(u_geometry, ivec2(texel % ROW_TEXELS, texel / ROW_TEXELS), 0);
}

void main() {
  int stripVerts = 2 * (u_segments + 3);           // the segment's own strip, caps included
  int segmentVerts = stripVerts + 2 * u_bridge;    // ids per segment
  int segment = gl_VertexID / segmentVerts;
  int local = clamp(gl_VertexID - segment * segmentVerts - u_bridge, 0, stripVerts - 1);
  vec4 points = geometryTexel(2 * segment);        // p0.xy, p1.xy
  vec4 tangents = geometryTexel(2 * segment + 1);  // p'0.xy, p'1.xy
  mat4x2 geometry = mat4x2(points.xy, points.zw, tangents.xy, tangents.zw);

  int pair = local >> 1;
  int k = clamp(pair - 1, 0, u_segments);
  float cap = pair == 0 ? -1.0 : (pair > u_segments + 1 ? 1.0 : 0.0);
  float side = (local & 1) == 0 ? -1.0 : 1.0;
  float t = float(k) / float(u_segments);

  vec4 T = vec4(t * t * t, t * t, t, 1.0);
  vec4 dT = vec4(3.0 * t * t, 2.0 * t, 1.0, 0.0);
  vec2 p = geometry * (T * u_basis);
  vec2 dp = geometry * (dT * u_basis);

  // Direction of travel in device pixels. Where p' = 0 (a cusp, or a zero end tangent) the curve
  // leaves along +p'' (arrives along -p'' at the far end); a curve that is a single point gets
  // an arbitrary direction. This is what keeps NaN out of normalize().
  vec2 toPx = u_worldToClip.xy * u_viewportPx * 0.5;
  vec2 dir = dp * toPx;
  if (dot(dir, dir) < 1e-8) {
    vec4 ddT = vec4(6.0 * t, 2.0, 0.0, 0.0);
    dir = (geometry * (ddT * u_basis)) * toPx * (t < 0.5 ? 1.0 : -1.0);
  }
  if (dot(dir, dir) < 1e-8) dir = vec2(1.0, 0.0);
  vec2 along = normalize(dir);
  vec2 normal = vec2(-along.y, along.x);

  float reach = u_halfWidthPx + AA_PAD_PX;
  vec2 offsetPx = normal * side * reach + along * cap * reach;
  vec2 clip = p * u_worldToClip.xy + u_worldToClip.zw + offsetPx / (u_viewportPx * 0.5);
  gl_Position = vec4(clip, 0.0, 1.0);
  v_strokePx = vec2(cap * reach, side * reach);
  v_point = p;
  v_tangent = dp;
  v_t = t;
}
