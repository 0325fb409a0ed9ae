#version 300 es
// The shader exercise's template (docs/shader.md): the student writes the body of basis(); the app
// puts it between the two marker lines (src/model/shader/shaderExercise.ts), compiles this in a program
// of its own, and captures v_point and v_weights by transform feedback, one vertex per t.
// What stands between the markers here is the starting text the student sees (it is wrong on
// purpose: two of the four powers of t are missing).
precision highp float;
precision highp int;

uniform mat4 u_basis;      // M, the slide's matrix (uploaded with transpose = true)
uniform mat4x2 u_geometry; // G: columns p0, p1, p'0, p'1 (world units)

layout(location = 0) in float a_t;

out vec2 v_point;   // p(t) = G * basis(t, M)
out vec4 v_weights; // basis(t, M)

// The weights [H0 H1 H2 H3](t) = [t^3 t^2 t 1] * M.
vec4 basis(float t, mat4 M) {
  // <student>
  // T is the row [t^3 t^2 t 1];
  // the weights are T * M.
  vec4 T = vec4(0.0, 0.0, t, 1.0);
  return T * M;
  // </student>
}

void main() {
  vec4 w = basis(a_t, u_basis);
  v_weights = w;
  v_point = u_geometry * w;
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
