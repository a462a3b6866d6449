// draw2d: glyphs (v_radius == 0) sample the font atlas; solid shapes (v_radius < 0) skip the
// texture fetch, the costliest part on llvmpipe; discs (v_radius > 0, v_uv in [-1, 1]) get an
// antialiased edge one pixel wide. No #version line: render/draw2d.cpp puts the
// platform's first.
in vec2 v_uv;
in vec4 v_color;
in float v_radius;

uniform sampler2D u_atlas;

out vec4 frag_color;

void main() {
  float coverage;
  if (v_radius < 0.0) {
    coverage = 1.0;
  } else if (v_radius > 0.0) {
    coverage = clamp((1.0 - length(v_uv)) * v_radius + 0.5, 0.0, 1.0);
  } else {
    coverage = texture(u_atlas, v_uv).r;
  }
  frag_color = vec4(v_color.rgb, v_color.a * coverage);
}
