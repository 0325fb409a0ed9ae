#version 300 es
// A dot: a disc of its colour inside a white outline, anti-aliased over one device pixel, as
// marks.frag draws a handle; premultiplied output.
precision highp float;

in vec2 v_local;
flat in vec4 v_color;
flat in vec2 v_shape;         // radius, outline (device px)
out vec4 fragColor;

void main() {
  float dist = length(v_local) - v_shape.x;
  float outer = clamp(0.5 - (dist - v_shape.y), 0.0, 1.0);
  float inner = clamp(0.5 - dist, 0.0, 1.0);
  vec3 rgb = v_color.rgb * inner + vec3(outer - inner);
  fragColor = vec4(rgb, outer) * v_color.a;
}
