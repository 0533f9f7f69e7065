#version 330 core
// A patch of the plane z = 0.

layout(location = 0) in vec2 a_position;  // m, world x and y

uniform mat4 u_view_projection;

out vec3 v_world;

void main() {
  v_world = vec3(a_position, 0.0);
  gl_Position = u_view_projection * vec4(v_world, 1.0);
}
