uniform vec4 u_color;
uniform vec3 u_horizon;
uniform float u_fog_density;
in float v_distance;
out vec4 o_color;

void main()
{
    vec2 from_centre = gl_PointCoord * 2.0 - 1.0;
    float disc = 1.0 - smoothstep(0.55, 1.0, dot(from_centre, from_centre));
    float fog = 1.0 - exp(-v_distance * u_fog_density);
    o_color = vec4(mix(u_color.rgb, u_horizon, fog), u_color.a * disc);
}
