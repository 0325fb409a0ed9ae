#version 300 es
// World-space grid and axes, computed per pixel (crisp at any zoom, no line geometry).
precision highp float;

uniform vec4 u_worldToClip;  // clip = world * xy + zw
uniform vec2 u_viewportPx;   // device pixels
uniform float u_pxPerUnit;   // device pixels per world unit
uniform float u_dpr;         // device pixels per CSS pixel
uniform vec3 u_background;
uniform vec3 u_minor;
uniform vec3 u_major;
uniform vec3 u_axis;

out vec4 fragColor;

// Distance in device pixels from this pixel to the nearest multiple of `step` along each axis.
vec2 lineDistancePx(vec2 world, float step) {
  vec2 f = abs(fract(world / step + 0.5) - 0.5) * step;
  return f * u_pxPerUnit;
}

float lineCoverage(vec2 distPx, float halfWidthPx) {
  vec2 c = clamp(halfWidthPx + 0.5 - distPx, 0.0, 1.0);
  return max(c.x, c.y);
}

void main() {
  vec2 clip = gl_FragCoord.xy / u_viewportPx * 2.0 - 1.0;
  vec2 world = (clip - u_worldToClip.zw) / u_worldToClip.xy;
  vec3 color = u_background;
  color = mix(color, u_minor, lineCoverage(lineDistancePx(world, 0.25), 0.5 * u_dpr));
  color = mix(color, u_major, lineCoverage(lineDistancePx(world, 1.0), 0.75 * u_dpr));
  color = mix(color, u_axis, lineCoverage(abs(world) * u_pxPerUnit, 1.0 * u_dpr));
  fragColor = vec4(color, 1.0);
}
