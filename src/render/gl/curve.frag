#version 300 es
// Anti-aliased stroke coverage with round caps, from the distance to the centre line (or, in a
// cap, to the end point). Written to the one-channel coverage mask, which blends with MAX so
// overlapping segment ends, joins and loops count once; curveComposite.frag adds the colour.
precision highp float;

uniform float u_halfWidthPx; // half the stroke width, device pixels
uniform float u_dashes;      // dashes along t (0 = solid), e.g. for an exercise's target curve

in vec2 v_strokePx;
in float v_t;
out vec4 coverage;           // .r: 0..1 (the mask is R8)

void main() {
  if (u_dashes > 0.0 && fract(v_t * u_dashes) > 0.6) discard;
  float c = clamp(u_halfWidthPx + 0.5 - length(v_strokePx), 0.0, 1.0);
  coverage = vec4(c, 0.0, 0.0, c);
}
