#version 300 es
// The world grid as thin quads, six vertices (two triangles) a line in one non-instanced draw
// (SwiftShader charges per instance): line i = gl_VertexID / 6; i < u_countX is the vertical line
// x = (ceil(xMin / step) + i) * step, the rest are horizontal. No vertex buffer. Drawing only the
// lines' pixels (not a full-screen pass) is what keeps this cheap in software GL.
precision highp float;
precision highp int;

uniform vec4 u_worldToClip;  // clip = world * xy + zw
uniform vec2 u_viewportPx;   // device pixels
uniform vec4 u_visible;      // visible world rectangle: xMin, yMin, xMax, yMax
uniform float u_step;        // world units between minor lines; every 4th is major, 0 is the axis
uniform int u_countX;        // number of vertical lines
uniform float u_dpr;         // device pixels per CSS pixel
uniform vec3 u_minor;
uniform vec3 u_major;
uniform vec3 u_axis;

out float v_acrossPx;
flat out float v_halfWidthPx;
flat out vec3 v_color;

void main() {
  int line = gl_VertexID / 6;
  int vertex = gl_VertexID - line * 6;
  // The quad's corners 0..3 (along = bit 0, side = bit 1) as triangles (0, 1, 2) and (2, 1, 3).
  int corner = vertex < 3 ? vertex : (vertex == 3 ? 2 : (vertex == 4 ? 1 : 3));
  bool vertical = line < u_countX;
  int i = vertical ? line : line - u_countX;
  float k = (vertical ? ceil(u_visible.x / u_step) : ceil(u_visible.y / u_step)) + float(i);
  int ki = int(abs(k) + 0.5);
  bool axis = ki == 0;
  bool major = (ki % 4) == 0;
  v_color = axis ? u_axis : (major ? u_major : u_minor);
  v_halfWidthPx = (axis ? 1.0 : (major ? 0.75 : 0.5)) * u_dpr;

  float along = float(corner & 1) * 2.0 - 1.0;  // from one viewport edge to the other
  float side = float(corner >> 1) * 2.0 - 1.0;   // either side of the line
  float reach = v_halfWidthPx + 1.0;
  float pos = k * u_step;
  vec2 clip = vertical
    ? vec2(pos * u_worldToClip.x + u_worldToClip.z + side * reach * 2.0 / u_viewportPx.x, along)
    : vec2(along, pos * u_worldToClip.y + u_worldToClip.w + side * reach * 2.0 / u_viewportPx.y);
  gl_Position = vec4(clip, 0.0, 1.0);
  v_acrossPx = side * reach;
}
