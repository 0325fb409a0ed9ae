#version 300 es
// Paints one slice of a long curve's first picture (coverageMask.ts): the canvas already shows
// the curve's colour at coverage s (the slices before) over what lies under it, and the mask now
// holds a ≥ s (those and this slice, MAX). Blending the colour at k = (a − s) / (1 − s)
// (premultiplied, ONE, ONE_MINUS_SRC_ALPHA) leaves the colour at a over what lies under it, as
// one paint at a would (curveComposite.frag; for s = 0 the same numbers), so where slices
// overlap nothing is blended twice.
precision highp float;

uniform sampler2D u_mask;   // R8 coverage so far, this slice's included (device pixels)
uniform sampler2D u_shown;  // R8 coverage the canvas already shows
uniform vec4 u_color;       // straight (non-premultiplied) RGBA

out vec4 fragColor;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float a = u_color.a * texelFetch(u_mask, p, 0).r;
  float s = u_color.a * texelFetch(u_shown, p, 0).r;
  float k = s >= 1.0 ? 0.0 : (a - s) / (1.0 - s);
  fragColor = vec4(u_color.rgb * k, k);
}
