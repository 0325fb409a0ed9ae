#version 300 es
// An anti-aliased grid line over the background. Drawn with blendEquation(MIN), so where lines
// cross the darker one wins whatever the draw order.
precision highp float;

uniform vec3 u_background;

in float v_acrossPx;
flat in float v_halfWidthPx;
flat in vec3 v_color;
out vec4 fragColor;

void main() {
  float coverage = clamp(v_halfWidthPx + 0.5 - abs(v_acrossPx), 0.0, 1.0);
  fragColor = vec4(mix(u_background, v_color, coverage), 1.0);
}
