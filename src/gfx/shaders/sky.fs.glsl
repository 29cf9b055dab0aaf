// A cold winter sky: deep blue zenith, pale horizon, a low warm sun with a
// disc and a glow. The glow is the lit shader's fog in-scattering, and the
// horizon its fog colour, so distant ground melts into the sky instead of
// ending at a seam; the same tone curve and grade follow, and the same
// light beyond white in alpha.
uniform vec3 u_ray_forward;   // camera forward
uniform vec3 u_ray_right;     // camera right * tan(fov_x / 2)
uniform vec3 u_ray_up;        // camera up * tan(fov_y / 2)
uniform vec3 u_sun_direction;
uniform vec3 u_sun_color;
uniform vec3 u_zenith;
uniform vec3 u_horizon;
uniform vec3 u_grade;
in vec2 v_ndc;
out vec4 o_color;

void main()
{
    vec3 ray = normalize(u_ray_forward + v_ndc.x * u_ray_right + v_ndc.y * u_ray_up);
    vec3 color = mix(u_horizon * u_horizon, u_zenith * u_zenith, pow(clamp(ray.y, 0.0, 1.0), 0.45));
    // The glow (the cosine to the 8th and 64th powers, by squaring) and
    // the disc shine through the air, as bright as the horizon.
    float sun = max(dot(ray, u_sun_direction), 0.0), disc = smoothstep(0.9994, 0.9997, sun);
    sun *= sun;
    sun *= sun;
    sun *= sun;
    float halo = sun * sun;
    halo *= halo;
    halo *= halo;
    color += u_horizon * u_horizon * u_sun_color * (0.2 * sun + 0.3 * halo + 12.0 * disc);
    color *= u_grade;
    float beyond = dot(max(color - 3.0, 0.0), vec3(0.1));
    color = color * (2.51 * color + 0.03) / (color * (2.43 * color + 0.59) + 0.14);
    // The curve greys the brights; winter light keeps its colours.
    color = max(mix(vec3(dot(color, vec3(0.3, 0.59, 0.11))), color, 1.45), 0.0);
    o_color = vec4(sqrt(clamp(color, 0.0, 1.0)), beyond * 0.125);
}
