// Thick lines: GL_LINES in world space, expanded to screen-space quads by line.geom.
layout(location = 0) in vec3 a_position;
uniform mat4 u_mvp;
void main() { gl_Position = u_mvp * vec4(a_position, 1.0); }
