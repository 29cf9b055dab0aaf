// Sun + sky lighting with distance fog towards the horizon colour.
uniform vec3 u_sun_direction;
uniform vec3 u_camera;
uniform vec3 u_horizon;
uniform vec4 u_tint;
uniform float u_fog_density;
in vec3 v_world;
in vec3 v_normal;
in vec4 v_color;
out vec4 o_color;

void main()
{
    vec3 normal = normalize(v_normal);
    float sun = max(dot(normal, u_sun_direction), 0.0);
    float sky = 0.5 + 0.5 * normal.y;
    vec3 albedo = v_color.rgb * u_tint.rgb;
    vec3 color = albedo * (vec3(1.0, 0.96, 0.9) * sun * 0.9 + vec3(0.55, 0.65, 0.8) * sky * 0.45);
    float distance_to_camera = length(v_world - u_camera);
    float fog = 1.0 - exp(-distance_to_camera * u_fog_density);
    o_color = vec4(mix(color, u_horizon, fog), v_color.a * u_tint.a);
}
