#version 330 core
// The sky: a gradient from the horizon to the zenith, brighter toward the sun.

in vec3 v_ray;

out vec4 o_colour;

void main() { o_colour = vec4(encode(sky(normalize(v_ray))), 1.0); }
