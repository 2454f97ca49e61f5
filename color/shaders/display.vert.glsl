#version 450 core
// A full-screen triangle; uv runs 0..1 over the viewport (texel centres at pixel centres).
out vec2 uv;

void main() {
  const vec2 corners[3] = vec2[3](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));
  gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0);
  uv = 0.5 * corners[gl_VertexID] + 0.5;
}
