#version 300 es
// One screen-aligned quad (gl_VertexID 0..3 as a triangle strip) over the device-pixel box that
// holds an overlay shape (the osculating circle, its centre dot, the bounding box); shape.frag
// decides each pixel's coverage from the shape's exact distance, so a circle of any radius is
// round without tessellation.
precision highp float;
precision highp int;

uniform vec4 u_boxPx;        // x0, y0, x1, y1: device pixels, bottom-up (already in the viewport)
uniform vec2 u_viewportPx;   // drawing buffer size, device pixels

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
  vec2 px = mix(u_boxPx.xy, u_boxPx.zw, corner);
  gl_Position = vec4(px / u_viewportPx * 2.0 - 1.0, 0.0, 1.0);
}
