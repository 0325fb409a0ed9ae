#version 300 es
// The comb's pieces: anti-aliased coverage from the distance across the piece and past its ends
// (square caps), times the colour, premultiplied (blended ONE, ONE_MINUS_SRC_ALPHA). The comb is
// opaque, so where pieces overlap (the outline's joints, a tooth meeting the outline) the core
// hides the double blend of the fringe.
precision highp float;

uniform vec4 u_color;        // straight RGBA

in vec2 v_strokePx;
flat in float v_lengthPx;
flat in float v_halfPx;
out vec4 fragColor;

void main() {
  float past = max(-v_strokePx.x, v_strokePx.x - v_lengthPx);
  float d = max(abs(v_strokePx.y), past);
  float c = clamp(v_halfPx + 0.5 - d, 0.0, 1.0);
  float a = u_color.a * c;
  fragColor = vec4(u_color.rgb * a, a);
}
