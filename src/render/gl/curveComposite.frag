#version 300 es
// Paints the curve's colour through its coverage mask, once per pixel, premultiplied (blended
// ONE, ONE_MINUS_SRC_ALPHA over the grid), so no pixel is blended twice however many segments
// covered it.
precision highp float;

uniform sampler2D u_mask;    // R8 coverage, the drawing buffer's size (device pixels)
uniform vec4 u_color;        // straight (non-premultiplied) RGBA

out vec4 fragColor;

void main() {
  float a = u_color.a * texelFetch(u_mask, ivec2(gl_FragCoord.xy), 0).r;
  fragColor = vec4(u_color.rgb * a, a);
}
