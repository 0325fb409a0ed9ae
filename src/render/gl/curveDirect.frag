#version 300 es
// One opaque segment (the lecture's curve) drawn straight onto the canvas in one pass: the same
// anti-aliased coverage as curve.frag, times the colour, premultiplied (blended ONE,
// ONE_MINUS_SRC_ALPHA). Without joins there is nothing to double-blend but a loop's crossing,
// where an opaque stroke's core hides it; the coverage mask (two passes) is for splines and
// translucent strokes.
precision highp float;

uniform float u_halfWidthPx; // half the stroke width, device pixels
uniform float u_dashes;      // dashes along t (0 = solid)
uniform vec4 u_color;        // straight (non-premultiplied) RGBA

in vec2 v_strokePx;
in float v_t;
out vec4 fragColor;

void main() {
  if (u_dashes > 0.0 && fract(v_t * u_dashes) > 0.6) discard;
  float c = clamp(u_halfWidthPx + 0.5 - length(v_strokePx), 0.0, 1.0);
  float a = u_color.a * c;
  fragColor = vec4(u_color.rgb * a, a);
}
