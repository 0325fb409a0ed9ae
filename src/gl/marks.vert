#version 300 es
// Flat 2D marks (handles, arrows, the moving point) as instanced quads with a signed-distance
// fragment shader. One instance per mark, read from a per-instance buffer (any number of marks):
//   a_ends   a.xy, b.xy      world end points (a == b for a disc)
//   a_color  rgba            straight colour
//   a_shape  radius, head, ring, inset   device px: half-width, arrow-head length (0 = no head),
//                            white outline width, and how far the b end is pulled back toward a.
precision highp float;

uniform vec4 u_worldToClip;  // clip = world * xy + zw
uniform vec2 u_viewportPx;   // device pixels

in vec4 a_ends;
in vec4 a_color;
in vec4 a_shape;

out vec2 v_local;            // device px in the mark's frame: x along a→b from a, y across
flat out vec4 v_color;
flat out vec4 v_shape;       // radius, head, ring, length (device px)

vec2 toPx(vec2 world) {
  return ((world * u_worldToClip.xy + u_worldToClip.zw) * 0.5 + 0.5) * u_viewportPx;
}

void main() {
  vec2 a = toPx(a_ends.xy);
  vec2 b = toPx(a_ends.zw);
  vec2 d = b - a;
  float len = length(d);
  vec2 along = len > 1e-3 ? d / len : vec2(1.0, 0.0);
  len = max(len - a_shape.w, 0.0);
  vec2 across = vec2(-along.y, along.x);
  float reach = a_shape.x + a_shape.z + max(a_shape.y * 0.6, 0.0) + 1.5;

  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)); // 0..1 square, strip order
  vec2 local = vec2(mix(-reach, len + reach, corner.x), mix(-reach, reach, corner.y));
  vec2 px = a + along * local.x + across * local.y;
  gl_Position = vec4(px / u_viewportPx * 2.0 - 1.0, 0.0, 1.0);
  v_local = local;
  v_color = a_color;
  v_shape = vec4(a_shape.xyz, len);
}
