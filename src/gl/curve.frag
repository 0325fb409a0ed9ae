#version 300 es
// Anti-aliased stroke with round caps: coverage from the distance to the centre line (or, in a
// cap, to the end point), output premultiplied.
precision highp float;

uniform vec4 u_color;        // straight (non-premultiplied) RGBA
uniform float u_halfWidthPx; // half the stroke width, device pixels
uniform float u_dashes;      // dashes along t (0 = solid), e.g. for an exercise's target curve

in vec2 v_strokePx;
in float v_t;
out vec4 fragColor;

void main() {
  if (u_dashes > 0.0 && fract(v_t * u_dashes) > 0.6) discard;
  float coverage = clamp(u_halfWidthPx + 0.5 - length(v_strokePx), 0.0, 1.0);
  float a = u_color.a * coverage;
  fragColor = vec4(u_color.rgb * a, a);
}
