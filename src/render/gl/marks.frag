#version 300 es
// Signed distance to a capsule (a disc when its length is 0) or an arrow (capsule shaft plus a
// triangular head ending at b), with an optional white outline; premultiplied output.
precision highp float;

in vec2 v_local;
flat in vec4 v_color;
flat in vec4 v_shape;        // radius, head, ring, length (device px)
out vec4 fragColor;

float capsule(vec2 p, float len, float r) {
  return length(p - vec2(clamp(p.x, 0.0, len), 0.0)) - r;
}

void main() {
  float r = v_shape.x;
  float len = v_shape.w;
  float head = min(v_shape.y, len);
  float dist;
  if (head > 0.0) {
    float hw = max(head * 0.55, r * 1.8);
    vec2 q = v_local - vec2(len, 0.0);           // relative to the tip
    float dBase = -(q.x + head);                  // inside when q.x > −head
    float dUpper = dot(q, normalize(vec2(hw, head)));
    float dLower = dot(q, normalize(vec2(hw, -head)));
    float tri = max(dBase, max(dUpper, dLower));
    dist = min(capsule(v_local, max(len - head * 0.8, 0.0), r), tri);
  } else {
    dist = capsule(v_local, len, r);
  }
  float ring = v_shape.z;
  float outer = clamp(0.5 - (dist - ring), 0.0, 1.0);
  float inner = clamp(0.5 - dist, 0.0, 1.0);
  // Premultiplied: the colour over its white outline.
  vec3 rgb = v_color.rgb * inner + vec3(outer - inner);
  fragColor = vec4(rgb, outer) * v_color.a;
}
