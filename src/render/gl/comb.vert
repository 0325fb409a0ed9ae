#version 300 es
// The curvature comb, evaluated here like the curve (curve.vert): gl_VertexID says which segment,
// which piece and which corner; G comes from the same kind of segment texture (segmentBuffer.ts)
// and M is the same u_basis, so p, p' and p'' are
//   p(t) = [t^3 t^2 t 1] M G,  p'(t) = [3t^2 2t 1 0] M G,  p''(t) = [6t 2 0 0] M G.
// The tooth at t is the unit left normal times kappa * u_scale (on the side the curve turns),
// its length clamped to u_maxTooth (world units) so a near-cusp cannot cross the screen; where
// p' = 0 there is no tooth (math/comb.ts combToothInto is the same formula in double).
//
// Layout of the ids: segment i owns ids i*V .. i*V + V - 1 with V = 4 * (S + 1) + 3 * S
// (S = u_samples), or (the renderer's instanced draw) instance j is segment u_firstSegment + j
// with ids 0 .. V - 1. Within a segment come first the S + 1 teeth, 4 ids each: tooth q from p
// to the tip at t = q/S; then the S outline pieces, 3 ids each: piece j from
// tip j to tip j + 1. Each piece is a rectangle of constant width in device pixels, its ends
// pushed out by the half-width (square caps), so the outline's pieces overlap where they meet.
// A tooth (long) is drawn as a quad, two indexed triangles (corners 0 1 2, 2 1 3: four runs of
// this shader, not six; the index buffer repeats two corners from its cache); an outline piece
// (a few px long) as one triangle holding its rectangle — corners 0 and 1 at its start, 2 past
// its end — comb.frag's coverage being 0 outside the rectangle: three vertices and one
// triangle, not four and two (software GL pays ~0.6 us a vertex, much of it the triangle's setup),
// for twice the rectangle's area of cheap fragments. (A tooth drawn so too — up to ~120 px
// long, twice its area — measured no faster; docs/performance.md, "Fourth pass".)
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

// A piece's coverage (comb.frag) is 0 from its half-width + 0.5 px on: its quad reaches exactly
// there (a wider one ran the fragment shader on a ring of pixels it then left at 0 — a third of a
// 1 px tooth's fragments, and the teeth's fill is most of a comb-on drag frame's GPU time).
const float AA_PAD_PX = 0.5;
const int TOOTH_IDS = 4;            // ids a tooth (its quad's corners)
const int LINK_IDS = 3;             // ids an outline piece (its triangle's corners)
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
  int teethIds = TOOTH_IDS * (u_samples + 1);
  int segmentVerts = teethIds + LINK_IDS * u_samples;
  int before = gl_VertexID / segmentVerts; // segments before this one in a non-instanced draw (the capture)
  int local = gl_VertexID - before * segmentVerts;
  int segment = u_firstSegment + gl_InstanceID + before;
  bool isTooth = local < teethIds;
  int k = isTooth ? local / TOOTH_IDS : (local - teethIds) / LINK_IDS; // the tooth, or the outline piece
  int corner = isTooth ? local - k * TOOTH_IDS : local - teethIds - LINK_IDS * k;
  bool quad = isTooth;
  vec4 points = geometryTexel(2 * segment);
  vec4 tangents = geometryTexel(2 * segment + 1);
  geometry = mat4x2(points.xy, points.zw, tangents.xy, tangents.zw);

  // A quad's corners: (end, side) = (0,-) (1,-) (0,+) (1,+); a triangle's: (0,-) (0,+) (1, 0).
  int end = quad ? corner & 1 : (corner == 2 ? 1 : 0);
  float side = quad ? (corner >= 2 ? 1.0 : -1.0) : (corner == 1 ? 1.0 : -1.0);

  vec2 a;
  vec2 b;
  vec4 here;
  float halfPx;
  if (isTooth) {
    here = sampleAt(k);
    a = here.xy;
    b = here.zw;
    halfPx = u_toothHalfPx;
  } else {
    vec4 first = sampleAt(k);
    vec4 second = sampleAt(k + 1);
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
  // The corner in (along from a, across), device px: the rectangle is [-reach, length + reach] x
  // [-reach, reach]; the least triangle holding it, (-reach, +-2 reach) and (2 length + 3 reach, 0).
  vec2 stroke = quad ? vec2(end == 0 ? -reach : lengthPx + reach, side * reach)
                     : (end == 0 ? vec2(-reach, 2.0 * side * reach) : vec2(2.0 * lengthPx + 3.0 * reach, 0.0));
  // (a quad's far corners are placed from b, as they always were)
  vec2 from = quad && end == 1 ? b : a;
  float beyond = quad && end == 1 ? reach : stroke.x;
  vec2 offsetPx = normal * stroke.y + along * beyond;
  vec2 clip = from * u_worldToClip.xy + u_worldToClip.zw + offsetPx / (u_viewportPx * 0.5);
  gl_Position = vec4(clip, 0.0, 1.0);
  v_base = here.xy;
  v_tip = here.zw;
  v_strokePx = stroke;
  v_lengthPx = lengthPx;
  v_halfPx = halfPx;
}
