layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_color;
layout(location = 3) in vec2 a_uv;
uniform mat4 u_view_projection;
uniform mat4 u_model;
uniform mat4 u_shadow_matrix;   // world to shadow-map texture space
uniform vec3 u_camera;
out vec3 v_world;
out vec3 v_normal;
out vec4 v_color;
out vec2 v_uv;
out vec3 v_shadow;
out float v_thinning;

void main()
{
    vec4 world = u_model * vec4(a_position, 1.0);
    v_world = world.xyz;
    // Placements use uniform scale (or a mirror), so the model matrix
    // itself carries normals correctly.
    v_normal = mat3(u_model) * a_normal;
    v_color = a_color;
    v_uv = a_uv;
    v_shadow = (u_shadow_matrix * world).xyz;
    // Height fog is denser low down, 1/e thinner every 80 m: the mean
    // density along the ray from the eye, relative to the ground's. It
    // changes slowly, so it is found per vertex, not per pixel.
    float rise = world.y - u_camera.y;
    v_thinning = max(abs(rise) > 1.0 ? (exp(-u_camera.y / 80.0) - exp(-world.y / 80.0)) * 80.0 / rise
                                     : exp(-u_camera.y / 80.0), 0.05);
    gl_Position = u_view_projection * world;
}
