#version 300 es
// The curvature comb, evaluated here like the curve (curve.vert): gl_VertexID says which segment,
// which piece and which corner; G comes from the same kind of segment texture (segmentBuffer.ts)
// and M is the same u_basis, so p, p' and p'' are
//   p(t) = [t^3 t^2 t 1] M G,  p'(t) = [3t^2 2t 1 0] M G,  p''(t) = [6t 2 0 0] M G.
// The tooth at t is the unit left normal times kappa * u_scale (on the side the curve turns),
// its length clamped to u_maxTooth (world units) so a near-cusp cannot cross the screen; where
// p' = 0 there is no tooth (math/comb.ts combToothInto is the same formula in double).
//
// Layout of the ids: segment i owns ids i*V .. i*V + V - 1 with V = 4 * (2 * u_samples + 1), or
// (the renderer's instanced draw) instance j is segment u_firstSegment + j with ids 0 .. V - 1.
// Within a segment, piece q (4 ids: its corners) is tooth q (from p to the tip at t = q/S,
// S = u_samples) for q = 0 .. S, then outline piece j = q - S - 1 (from tip j to tip j + 1).
// Each piece is a quad of constant width in device pixels, its ends pushed out by the half-width
// (square caps), so the outline's pieces overlap where they meet. The renderer draws each quad
// as two indexed triangles (corners 0 1 2, 2 1 3): four runs of this shader a piece, not six
// (software GL pays ~0.6 us a vertex; the index buffer repeats two corners from its cache).
precision highp float;
precision highp int;

uniform mat4 u_basis;               // M, uploaded with transpose = true (as curve.vert)
uniform int u_samples;              // S: teeth at t = k / S, k = 0 .. S
uniform int u_firstSegment;         // the segment of instance 0 (0 when not instanced)
uniform highp sampler2D u_geometry; // RGBA32F: texel 2i = p0.xy p1.xy, 2i+1 = p'0.xy p'1.xy (world)
uniform vec4 u_worldToClip;         // clip = world * xy + zw
uniform vec2 u_viewportPx;          // drawing buffer size, device pixels
uniform float u_scale;              // world units^2: a tooth is kappa * u_scale long
uniform float u_maxTooth;           // the longest tooth, world units
uniform float u_toothHalfPx;        // half the teeth's width, device pixels
uniform float u_outlineHalfPx;      // half the outline's width, device pixels

out vec2 v_base;                    // p at this vertex's sample, world (captured in the parity test)
out vec2 v_tip;                     // p + tooth at that sample, world
out vec2 v_strokePx;                // (along from the piece's start, across), device pixels
flat out float v_lengthPx;          // the piece's length, device pixels
flat out float v_halfPx;            // its half-width, device pixels

const float AA_PAD_PX = 1.0;
const int ROW_TEXELS = 256;         // texels per row of u_geometry (floatTexture.ts)

mat4x2 geometry;

vec4 geometryTexel(int texel) {
  return texelFetch(u_geometry, ivec2(texel % ROW_TEXELS, texel / ROW_TEXELS), 0);
}

// p(t) into .xy and its tooth's tip into .zw (world).
vec4 sampleAt(int k) {
  float t = float(k) / float(u_samples);
  vec2 p = geometry * (vec4(t * t * t, t * t, t, 1.0) * u_basis);
  vec2 dp = geometry * (vec4(3.0 * t * t, 2.0 * t, 1.0, 0.0) * u_basis);
  vec2 ddp = geometry * (vec4(6.0 * t, 2.0, 0.0, 0.0) * u_basis);
  float s2 = dot(dp, dp);
  if (!(s2 > 0.0)) return vec4(p, p);
  float s = sqrt(s2);
  // |kappa| * scale against the clamp before dividing: a tiny |p'| gives the longest tooth.
  float cross2 = dp.x * ddp.y - dp.y * ddp.x;
  float wanted = abs(cross2) * u_scale;
  float limit = u_maxTooth * s2 * s;
  float len = wanted >= limit ? (wanted > 0.0 ? u_maxTooth : 0.0) : wanted / (s2 * s);
  vec2 tooth = vec2(-dp.y, dp.x) * (sign(cross2) * len / s);
  return vec4(p, p + tooth);
}

void main() {
  int pieces = 2 * u_samples + 1;
  int segmentVerts = 4 * pieces;
  int before = gl_VertexID / segmentVerts; // segments before this one in a non-instanced draw (the capture)
  int local = gl_VertexID - before * segmentVerts;
  int segment = u_firstSegment + gl_InstanceID + before;
  int piece = local / 4;
  int corner = local - piece * 4;
  vec4 points = geometryTexel(2 * segment);
  vec4 tangents = geometryTexel(2 * segment + 1);
  geometry = mat4x2(points.xy, points.zw, tangents.xy, tangents.zw);

  // The quad's corners: (end, side) = (0,-) (1,-) (0,+) (1,+).
  int end = corner & 1;
  float side = corner >= 2 ? 1.0 : -1.0;

  vec2 a;
  vec2 b;
  vec4 here;
  float halfPx;
  if (piece <= u_samples) {
    here = sampleAt(piece);
    a = here.xy;
    b = here.zw;
    halfPx = u_toothHalfPx;
  } else {
    int j = piece - u_samples - 1;
    vec4 first = sampleAt(j);
    vec4 second = sampleAt(j + 1);
    a = first.zw;
    b = second.zw;
    here = end == 0 ? first : second;
    halfPx = u_outlineHalfPx;
  }

  vec2 toPx = u_worldToClip.xy * u_viewportPx * 0.5;
  vec2 dir = (b - a) * toPx;
  float lengthPx = length(dir);
  vec2 along = lengthPx > 1e-6 ? dir / lengthPx : vec2(1.0, 0.0);
  vec2 normal = vec2(-along.y, along.x);
  float reach = halfPx + AA_PAD_PX;
  vec2 from = end == 0 ? a : b;
  float beyond = end == 0 ? -reach : reach;
  vec2 offsetPx = normal * side * reach + along * beyond;
  vec2 clip = from * u_worldToClip.xy + u_worldToClip.zw + offsetPx / (u_viewportPx * 0.5);
  gl_Position = vec4(clip, 0.0, 1.0);
  v_base = here.xy;
  v_tip = here.zw;
  v_strokePx = vec2(end == 0 ? -reach : lengthPx + reach, side * reach);
  v_lengthPx = lengthPx;
  v_halfPx = halfPx;
}
