#version 330 core
// Instanced boxes and rods: each instance brings its model matrix and colour.

layout(location = 0) in vec3 a_position;  // mesh frame
layout(location = 1) in vec3 a_normal;
layout(location = 2) in mat4 i_model;     // locations 2-5
layout(location = 6) in vec4 i_colour;    // sRGB; a: 1 seams on the edges, 0.5 soft long sides, 0 plain

uniform mat4 u_view_projection;

out vec3 v_world;
out vec3 v_normal;
out vec3 v_local;
flat out vec3 v_local_normal;
flat out vec4 v_colour;

void main() {
  vec4 world = i_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = normalize(transpose(inverse(mat3(i_model))) * a_normal);
  v_local = a_position;
  v_local_normal = a_normal;
  v_colour = i_colour;
  gl_Position = u_view_projection * world;
}
