// Glyphs standing in the world (signs, the falling ones and zeros): quads
// with atlas coordinates, built on the CPU each frame.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec2 a_uv;
uniform mat4 u_view_projection;
uniform vec3 u_camera;
out vec2 v_uv;
out float v_distance;

void main()
{
    v_uv = a_uv;
    v_distance = length(a_position - u_camera);
    gl_Position = u_view_projection * vec4(a_position, 1.0);
}
