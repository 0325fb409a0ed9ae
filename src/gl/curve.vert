#version 300 es
// A chain of cubic segments, one instance per segment, each evaluated per vertex in the
// lecture's form
//   p(t) = [t^3 t^2 t 1] * M * [p0 p1 p'0 p'1]^T
// and extruded into a triangle strip of constant width in device pixels, with round caps at both
// ends of every segment (overlapping caps are harmless: the strips draw into a max-coverage mask,
// see curveRenderer.ts). No vertex buffer: vertex pair k+1 (ids 2k+2, 2k+3) is sample k at
// t = k / u_segments; pair 0 and the last pair repeat t = 0 and t = 1, pushed outward along the
// curve to make room for the caps. The instance's G comes from the per-segment attributes.
precision highp float;
precision highp int;

uniform mat4 u_basis;        // M, uploaded with transpose = true so u_basis is the slide's matrix
uniform int u_segments;      // strip segments per curve segment; samples = u_segments + 1
uniform vec4 u_worldToClip;  // clip = world * xy + zw
uniform vec2 u_viewportPx;   // drawing buffer size, device pixels
uniform float u_halfWidthPx; // half the stroke width, device pixels

layout(location = 0) in vec4 a_points;   // per instance: p0.xy, p1.xy (world units)
layout(location = 1) in vec4 a_tangents; // per instance: p'0.xy, p'1.xy (world units per unit t)

out vec2 v_strokePx;         // (along past the end, across) from the centre line, device pixels
out vec2 v_point;            // p(t), world: captured by transform feedback in the parity tests
out vec2 v_tangent;          // p'(t), world
out float v_t;               // the segment's parameter, for dashes

const float AA_PAD_PX = 1.0; // room for the anti-aliased fringe outside the nominal width

void main() {
  mat4x2 geometry = mat4x2(a_points.xy, a_points.zw, a_tangents.xy, a_tangents.zw);
  int pair = gl_VertexID >> 1;
  int k = clamp(pair - 1, 0, u_segments);
  float cap = pair == 0 ? -1.0 : (pair > u_segments + 1 ? 1.0 : 0.0);
  float side = (gl_VertexID & 1) == 0 ? -1.0 : 1.0;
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
