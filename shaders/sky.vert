#version 330 core
// One triangle that covers the screen at the far plane, behind everything drawn. The
// view ray through a pixel is linear in screen position, so it is made per vertex.

uniform mat3 u_camera_to_world;  // the camera's rotation
uniform vec2 u_tan_half_fov;     // tangents of half the horizontal and vertical field of view

out vec3 v_ray;

void main() {
  vec2 ndc = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  v_ray = u_camera_to_world * vec3(ndc * u_tan_half_fov, -1.0);
  gl_Position = vec4(ndc, 1.0, 1.0);
}
