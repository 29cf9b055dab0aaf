// Sun with shadows + sky light, optional textures, distance fog towards the
// horizon colour so far ground melts into the sky.
uniform vec3 u_sun_direction;
uniform vec3 u_camera;
uniform vec3 u_horizon;
uniform vec4 u_tint;
uniform float u_fog_density;
uniform float u_unlit;          // 1 = emissive (screens, placeholders)
// 3-D texture sampled at world position / scale (SPEC 3.4): no texture
// coordinates, so the terrain has no seams. u_detail_offset moves it (the
// animated stone).
uniform sampler3D u_detail;
uniform float u_detail_per_m;
uniform float u_detail_amount;
uniform vec3 u_detail_offset;
uniform float u_detail_terrain; // 1 = terrain: two scales, rock on slopes
// 2-D texture through the vertex uv (the flag).
uniform sampler2D u_surface;
uniform float u_surface_amount;
uniform sampler2DShadow u_shadow_map;
uniform float u_shadow_texel;
in vec3 v_world;
in vec3 v_normal;
in vec4 v_color;
in vec2 v_uv;
in vec3 v_shadow;
out vec4 o_color;

float sun_visibility(vec3 p, float slope)
{
    if (p.x <= 0.0 || p.y <= 0.0 || p.x >= 1.0 || p.y >= 1.0 || p.z >= 1.0)
        return 1.0;
    // Slope-scaled bias against acne, 4-tap percentage-closer filter.
    float bias = 0.0006 + 0.0025 * slope;
    float d = p.z - bias, t = u_shadow_texel;
    float lit = texture(u_shadow_map, vec3(p.xy + vec2(-0.5, -0.5) * t, d));
    lit += texture(u_shadow_map, vec3(p.xy + vec2(0.5, -0.5) * t, d));
    lit += texture(u_shadow_map, vec3(p.xy + vec2(-0.5, 0.5) * t, d));
    lit += texture(u_shadow_map, vec3(p.xy + vec2(0.5, 0.5) * t, d));
    return lit * 0.25;
}

void main()
{
    vec3 normal = normalize(gl_FrontFacing ? v_normal : -v_normal);
    vec3 albedo = v_color.rgb * u_tint.rgb;
    // A detail texture tints the surface (2.0: its colours are the
    // surface's, vertex colour 0.5 grey). The terrain samples it at two
    // scales, the second at an odd ratio so their repeats never line up,
    // and far away the fine one, whose repeat would show as a regular
    // pattern across a mountainside, fades out.
    vec3 p = (v_world + u_detail_offset) * u_detail_per_m;
    vec3 fine = texture(u_detail, p).rgb, coarse = texture(u_detail, p * 0.137 + 0.31).rgb;
    float far = clamp(length(v_world - u_camera) / 300.0, 0.0, 1.0);
    vec3 detail = mix(fine * 2.0, mix(fine * coarse * 1.6, coarse * 1.15, far), u_detail_terrain);
    float steep = mix(1.0, clamp((0.97 - normal.y) * 6.0, 0.25, 1.0), u_detail_terrain);
    albedo *= mix(vec3(1.0), detail, u_detail_amount * steep);
    albedo = mix(albedo, albedo * texture(u_surface, v_uv).rgb, u_surface_amount);

    float facing = dot(normal, u_sun_direction);
    float sun = max(facing, 0.0) * sun_visibility(v_shadow, 1.0 - abs(facing));
    float sky = 0.5 + 0.5 * normal.y;
    vec3 light = vec3(1.0, 0.96, 0.9) * sun * 1.25 + vec3(0.55, 0.65, 0.8) * sky * 0.6;
    vec3 color = mix(albedo * light, albedo, u_unlit);
    float fog = 1.0 - exp(-length(v_world - u_camera) * u_fog_density);
    o_color = vec4(mix(color, u_horizon, fog), v_color.a * u_tint.a);
}
