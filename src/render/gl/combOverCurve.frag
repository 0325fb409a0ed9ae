#version 300 es
// The comb's paint and the curve's in one pass (combLayers.ts, when nothing is drawn between
// them): the curve's colour through its coverage mask, the comb's through its layer over it,
// premultiplied, blended ONE, ONE_MINUS_SRC_ALPHA onto the canvas. Comb over curve over the
// canvas is K + (1 - Ka)(C + (1 - Ca) d) = (K + (1 - Ka) C) + (1 - Ka)(1 - Ca) d, so this is the
// two paints' blend, one rounding to 8 bits fewer. Both textures must be right wherever the
// pass is scissored to (the curve's mask is cleared over the whole damage when its paint is
// deferred); a test of each texel against a box cost SwiftShader more than the second paint.
precision highp float;

uniform sampler2D u_mask;    // the comb's layer: R8 coverage, the drawing buffer's size
uniform vec4 u_color;        // the comb's straight RGBA
uniform sampler2D u_under;   // the curve's coverage mask (coverageMask.ts)
uniform vec4 u_underColor;   // the curve's straight RGBA

out vec4 fragColor;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float k = u_color.a * texelFetch(u_mask, p, 0).r;
  float c = u_underColor.a * texelFetch(u_under, p, 0).r;
  fragColor = vec4(u_color.rgb * k, k) + (1.0 - k) * vec4(u_underColor.rgb * c, c);
}
