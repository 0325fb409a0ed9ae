#version 300 es
// The shader exercise draws nothing (rasterizer discard); a program needs a fragment shader.
precision mediump float;

out vec4 o_color;

void main() {
  o_color = vec4(0.0);
}
