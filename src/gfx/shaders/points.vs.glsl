// Particles as round points sized by depth: xyz = world position, w = size
// in metres, so near flakes are large and far ones specks (SPEC 3.9).
layout(location = 0) in vec4 a_point;
uniform mat4 u_view_projection;
uniform vec3 u_camera;
uniform float u_pixels_per_metre_at_1m;
out float v_distance;

void main()
{
    gl_Position = u_view_projection * vec4(a_point.xyz, 1.0);
    v_distance = length(a_point.xyz - u_camera);
    gl_PointSize = clamp(a_point.w * u_pixels_per_metre_at_1m / max(v_distance, 0.1), 1.0, 48.0);
}
