// A cold winter sky: deep blue zenith, pale horizon, a low white sun.
// The horizon colour is the one the lit shader fogs towards, so distant
// ground melts into the sky instead of ending at a seam.
uniform vec3 u_ray_forward;   // camera forward
uniform vec3 u_ray_right;     // camera right * tan(fov_x / 2)
uniform vec3 u_ray_up;        // camera up * tan(fov_y / 2)
uniform vec3 u_sun_direction;
uniform vec3 u_zenith;
uniform vec3 u_horizon;
in vec2 v_ndc;
out vec4 o_color;

void main()
{
    vec3 ray = normalize(u_ray_forward + v_ndc.x * u_ray_right + v_ndc.y * u_ray_up);
    float height = clamp(ray.y, 0.0, 1.0);
    vec3 color = mix(u_horizon, u_zenith, pow(height, 0.45));
    float sun = max(dot(ray, u_sun_direction), 0.0);
    color += vec3(1.0, 0.95, 0.85) * (pow(sun, 600.0) * 2.0 + pow(sun, 12.0) * 0.25);
    o_color = vec4(color, 1.0);
}
