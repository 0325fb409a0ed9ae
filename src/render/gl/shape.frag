#version 300 es
// Coverage of an overlay shape from the distance of the pixel's centre (gl_FragCoord, device px,
// bottom-up) to it: 0 a ring (the osculating circle: |distance to the centre - radius|), 1 a disc
// (its centre), 2 a rectangle's outline (the bounding box). Anti-aliased over one pixel, times
// the colour, premultiplied.
precision highp float;

uniform int u_kind;          // 0 ring, 1 disc, 2 rectangle outline
uniform vec2 u_centerPx;     // ring and disc: the centre, device px
uniform float u_radiusPx;    // ring and disc: the radius, device px
uniform vec4 u_rectPx;       // rectangle: x0, y0, x1, y1, device px
uniform float u_halfPx;      // ring and rectangle: half the line width, device px
uniform vec4 u_color;        // straight RGBA
out vec4 fragColor;

void main() {
  vec2 q = gl_FragCoord.xy;
  float c;
  if (u_kind == 0) {
    c = clamp(u_halfPx + 0.5 - abs(length(q - u_centerPx) - u_radiusPx), 0.0, 1.0);
  } else if (u_kind == 1) {
    c = clamp(u_radiusPx + 0.5 - length(q - u_centerPx), 0.0, 1.0);
  } else {
    vec2 lo = u_rectPx.xy;
    vec2 hi = u_rectPx.zw;
    vec2 out2 = max(max(lo - q, q - hi), 0.0);
    vec2 in2 = min(q - lo, hi - q);
    float d = (out2.x > 0.0 || out2.y > 0.0) ? length(out2) : min(in2.x, in2.y);
    c = clamp(u_halfPx + 0.5 - d, 0.0, 1.0);
  }
  float a = u_color.a * c;
  fragColor = vec4(u_color.rgb * a, a);
}
