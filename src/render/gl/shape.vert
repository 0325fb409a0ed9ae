#version 300 es
// One screen-aligned quad (gl_VertexID 0..3 as a triangle strip) over the device-pixel box that
// holds an overlay shape (its centre dot, the bounding box), or for the osculating circle a band
// of u_ringPieces trapezoids round it (gl_VertexID 0 .. 2·pieces + 1, inner and outer corners in
// turn): inner corners on radius r − h, outer ones on (r + h) / cos(½ step), so the band holds
// every pixel within h of the circle and little else (a box round a large circle covered the
// whole canvas, ~8 ms a frame in software GL). shape.frag decides each pixel's coverage from the
// shape's exact distance, so a circle of any radius is round whatever the pieces.
precision highp float;
precision highp int;

uniform vec4 u_boxPx;        // x0, y0, x1, y1: device pixels, bottom-up (already in the viewport)
uniform vec2 u_viewportPx;   // drawing buffer size, device pixels
uniform int u_ringPieces;    // 0: the box; else the ring's band in this many pieces
uniform vec2 u_centerPx;     // the ring's centre, device px
uniform float u_radiusPx;    // the ring's radius, device px
uniform float u_reachPx;     // h: half the line width plus the anti-aliased pixel, device px

const float TAU = 6.28318530718;

void main() {
  vec2 px;
  if (u_ringPieces > 0) {
    float step = TAU / float(u_ringPieces);
    float a = float(gl_VertexID >> 1) * step;
    float r = (gl_VertexID & 1) == 0 ? max(u_radiusPx - u_reachPx, 0.0) : (u_radiusPx + u_reachPx) / cos(0.5 * step);
    px = u_centerPx + r * vec2(cos(a), sin(a));
  } else {
    vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1));
    px = mix(u_boxPx.xy, u_boxPx.zw, corner);
  }
  gl_Position = vec4(px / u_viewportPx * 2.0 - 1.0, 0.0, 1.0);
}
