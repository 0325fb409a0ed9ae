#version 300 es
// Flat 2D marks (handles, arrows, the moving point) as instanced quads with a signed-distance
// fragment shader. One instance per mark. Up to UNIFORM_MARKS marks come from a uniform array
// (u_marks[3i .. 3i+2], no buffer upload: the lecture's handful of marks per drag frame); more
// come from a per-instance buffer (any number: a spline's handles for every knot). Per mark:
//   a_ends   a.xy, b.xy      world end points (a == b for a disc)
//   a_color  rgba            straight colour
//   a_shape  radius, head, ring, inset   device px: half-width, arrow-head length (0 = no head),
//                            white outline width, and how far the b end is pulled back toward a.
precision highp float;

const int UNIFORM_MARKS = 64;  // 192 vectors: within WebGL2's minimum of 256 vertex uniform vectors
uniform vec4 u_marks[UNIFORM_MARKS * 3];
uniform bool u_fromBuffer;   // true: the a_* attributes; false: u_marks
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
  int i = min(gl_InstanceID, UNIFORM_MARKS - 1) * 3; // in range even when the buffer is read
  vec4 ends = u_fromBuffer ? a_ends : u_marks[i];
  vec4 color = u_fromBuffer ? a_color : u_marks[i + 1];
  vec4 shape = u_fromBuffer ? a_shape : u_marks[i + 2];
  vec2 a = toPx(ends.xy);
  vec2 b = toPx(ends.zw);
  vec2 d = b - a;
  float len = length(d);
  vec2 along = len > 1e-3 ? d / len : vec2(1.0, 0.0);
  len = max(len - shape.w, 0.0);
  vec2 across = vec2(-along.y, along.x);
  float reach = shape.x + shape.z + max(shape.y * 0.6, 0.0) + 1.5;

  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)); // 0..1 square, strip order
  vec2 local = vec2(mix(-reach, len + reach, corner.x), mix(-reach, reach, corner.y));
  vec2 px = a + along * local.x + across * local.y;
  gl_Position = vec4(px / u_viewportPx * 2.0 - 1.0, 0.0, 1.0);
  v_local = local;
  v_color = color;
  v_shape = vec4(shape.xyz, len);
}
