#version 330 core
// Modules, marks and the trail: Blinn-Phong with shadows. Cubes get a seam along their
// edges; the trail's long sides fade out over a pixel, so that it needs no multisampling.

in vec3 v_world;
in vec3 v_normal;
in vec3 v_local;
flat in vec3 v_local_normal;
flat in vec4 v_colour;

out vec4 o_colour;

// how far into the seam a point of a unit cube's face lies: 0 inside, 1 on an edge
float seam(vec3 local, vec3 face_normal) {
  vec3 across = abs(local) * (1.0 - abs(face_normal));
  float to_edge = 0.5 - max(across.x, max(across.y, across.z));
  float width = max(0.035, 1.2 * fwidth(to_edge));
  return 1.0 - smoothstep(0.4 * width, width, to_edge);
}

void main() {
  vec3 albedo = to_linear(v_colour.rgb);
  if (v_colour.a > 0.75) {
    // dark cubes get a light seam, light ones a dark seam
    float luminance = dot(albedo, vec3(0.2126, 0.7152, 0.0722));
    vec3 seam_colour = luminance > 0.05 ? albedo * 0.22 : albedo + vec3(0.09);
    albedo = mix(albedo, seam_colour, seam(v_local, v_local_normal));
  }
  float coverage = 1.0;
  if (v_colour.a > 0.25 && v_colour.a < 0.75) {
    // the top face only, fading to nothing over the last pixel before each long side
    float to_side = 0.5 - abs(v_local.y);
    coverage = clamp(to_side / max(fwidth(v_local.y), 1e-5), 0.0, 1.0) * step(0.5, v_local_normal.z);
  }
  vec3 colour = shade(albedo, normalize(v_normal), v_world, 48.0, 0.25);
  o_colour = vec4(encode(fog(colour, v_world)), coverage);
}
