// draw2d: pixel coordinates (origin top-left, y down) to clip space. No #version line:
// render/draw2d.cpp puts the platform's first (GLSL 3.30 natively, ES 3.00 in the browser).
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_color;
layout(location = 3) in float a_radius;

uniform vec2 u_viewport;  // width, height in pixels

out vec2 v_uv;
out vec4 v_color;
out float v_radius;

void main() {
  vec2 ndc = vec2(a_pos.x / u_viewport.x * 2.0 - 1.0, 1.0 - a_pos.y / u_viewport.y * 2.0);
  gl_Position = vec4(ndc, 0.0, 1.0);
  v_uv = a_uv;
  v_color = a_color;
  v_radius = a_radius;
}
