// Shared by every fragment shader (inserted after its #version line): sunlight with a
// shadow map, sky and ground ambient light, the sky gradient, distance fog and the
// output encoding. Colours are linear until encode(). The renderer is a CPU rasteriser
// that runs both sides of every branch, so the costly parts (shadow lookups, powers)
// are kept few.

uniform vec3 u_to_sun;                 // unit vector toward the light
uniform vec3 u_eye;                    // m, camera position
uniform mat4 u_light_view_projection;  // world to shadow-map clip space
uniform sampler2DShadow u_shadow_map;
uniform float u_shadow_texel;          // m, world size of one shadow-map texel
uniform float u_fog_distance;          // m, distance at which fog hides 63 % of a colour

const vec3 kSun = vec3(1.00, 0.94, 0.84) * 1.05;
const vec3 kSkyZenith = vec3(0.13, 0.27, 0.56);
const vec3 kSkyHorizon = vec3(0.64, 0.72, 0.81);
const vec3 kSkyAmbient = vec3(0.28, 0.33, 0.40);
const vec3 kGroundAmbient = vec3(0.14, 0.13, 0.11);

// gamma 2: close to sRGB and much cheaper than pow()
vec3 to_linear(vec3 srgb) { return srgb * srgb; }
vec3 encode(vec3 linear) { return sqrt(clamp(linear, 0.0, 1.0)); }

vec3 sky(vec3 dir) {
  float height = clamp(dir.z, 0.0, 1.0);
  vec3 colour = mix(kSkyHorizon, kSkyZenith, sqrt(height));
  return colour + kSun * 0.2 * pow(max(dot(dir, u_to_sun), 0.0), 32.0);
}

// fraction of sunlight that reaches p on a surface with normal n: 1 lit, 0 in shadow.
// Four filtered taps on a rotated grid soften the edge over about three texels.
float sunlight(vec3 p, vec3 n) {
  // moving the lookup along the normal keeps surfaces from shadowing themselves
  vec4 q = u_light_view_projection * vec4(p + n * (2.0 * u_shadow_texel), 1.0);
  vec3 s = q.xyz * 0.5 + 0.5;  // orthographic: w = 1
  vec2 texel = 1.0 / vec2(textureSize(u_shadow_map, 0));
  float depth = s.z - 0.0005;
  float sum = texture(u_shadow_map, vec3(s.xy + vec2(-0.5, -1.5) * texel, depth));
  sum += texture(u_shadow_map, vec3(s.xy + vec2(1.5, -0.5) * texel, depth));
  sum += texture(u_shadow_map, vec3(s.xy + vec2(0.5, 1.5) * texel, depth));
  sum += texture(u_shadow_map, vec3(s.xy + vec2(-1.5, 0.5) * texel, depth));
  // outside the map nothing casts a shadow
  bool inside = all(greaterThan(s.xy, vec2(0.0))) && all(lessThan(s.xy, vec2(1.0))) && s.z < 1.0;
  return inside ? sum * 0.25 : 1.0;
}

// Blinn-Phong under the sun plus a hemisphere of sky and ground light
vec3 shade(vec3 albedo, vec3 n, vec3 p, float shininess, float specular) {
  float diffuse = max(dot(n, u_to_sun), 0.0);
  float lit = sunlight(p, n);
  vec3 half_way = normalize(u_to_sun + normalize(u_eye - p));
  float highlight = diffuse > 0.0 ? specular * pow(max(dot(n, half_way), 0.0), shininess) : 0.0;
  vec3 ambient = mix(kGroundAmbient, kSkyAmbient, n.z * 0.5 + 0.5);
  return albedo * (ambient + kSun * (diffuse * lit)) + kSun * (highlight * lit);
}

// far things fade into the horizon
vec3 fog(vec3 colour, vec3 p) {
  vec3 d = p - u_eye;
  float amount = 1.0 - exp(-dot(d, d) / (u_fog_distance * u_fog_distance));
  return mix(colour, kSkyHorizon, amount);
}
