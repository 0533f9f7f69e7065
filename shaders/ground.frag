#version 330 core
// The ground: a 10 cm checker with a line every metre, so distances can be read off.
// Built twice: with ADAM_SHADOWS for the patch the robot's shadow can fall on, and
// without for the rest, which is most of the picture.

in vec3 v_world;

out vec4 o_colour;

const float kTile = 0.1;             // m
const float kLineHalfWidth = 0.006;  // m

// a checker box-filtered over the pixel's footprint, so it fades to grey with distance
// instead of flickering (after Inigo Quilez, "filterable procedurals")
float checker(vec2 p) {
  vec2 w = max(fwidth(p), vec2(1e-4));
  vec2 i = 2.0 * (abs(fract((p - 0.5 * w) * 0.5) - 0.5) - abs(fract((p + 0.5 * w) * 0.5) - 0.5)) / w;
  return 0.5 - 0.5 * i.x * i.y;
}

// coverage of the lines x = k and y = k (k whole metres), at least a pixel wide
float metre_lines(vec2 p) {
  vec2 to_line = abs(fract(p + 0.5) - 0.5);
  vec2 w = max(fwidth(p), vec2(1e-5));
  vec2 half_width = max(vec2(kLineHalfWidth), 0.75 * w);
  vec2 coverage = clamp((half_width - to_line) / w + 0.5, 0.0, 1.0) * (kLineHalfWidth / half_width);
  return max(coverage.x, coverage.y);
}

void main() {
  vec3 light_tile = to_linear(vec3(0.80, 0.77, 0.70));
  vec3 dark_tile = to_linear(vec3(0.69, 0.66, 0.60));
  vec3 line = to_linear(vec3(0.36, 0.33, 0.30));
  vec3 albedo = mix(light_tile, dark_tile, checker(v_world.xy / kTile));
  albedo = mix(albedo, line, metre_lines(v_world.xy));
#ifdef ADAM_SHADOWS
  float lit = sunlight(v_world, vec3(0.0, 0.0, 1.0));
#else
  float lit = 1.0;
#endif
  // matte and flat: the sky's ambient light and the sun at its height
  vec3 colour = albedo * (kSkyAmbient + kSun * (max(u_to_sun.z, 0.0) * lit));
  o_colour = vec4(encode(fog(colour, v_world)), 1.0);
}
