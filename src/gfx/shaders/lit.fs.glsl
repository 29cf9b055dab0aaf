// A low winter sun: warm key light through the shadow map, the blue sky's
// light where the sun does not reach, a little warm bounce from the snow,
// glints on sunlit snow; height fog that takes the sun's colour towards
// it; a filmic tone curve and the beat's colour grade. Light is summed in
// linear terms (colours squared in, square root out).
uniform vec3 u_sun_direction;
uniform vec3 u_sun_color;       // linear, may exceed 1
uniform vec3 u_camera;
uniform vec3 u_horizon;
uniform vec3 u_grade;           // the beat's colour grade, a gain per channel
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

const vec3 SKY = vec3(0.2, 0.32, 0.68) * 0.8;
const vec3 ROCK = vec3(0.3, 0.25, 0.21);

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

// A fixed random value per cell of world space: glints stay put.
float cell_hash(vec3 cell)
{
    return fract(sin(dot(cell, vec3(12.9898, 78.233, 37.719))) * 43758.5453);
}

void main()
{
    vec3 normal = normalize(gl_FrontFacing ? v_normal : -v_normal);
    vec3 to_eye = u_camera - v_world;
    float distance = length(to_eye);
    vec3 view = to_eye / distance;
    vec3 albedo = v_color.rgb * u_tint.rgb;
    // A detail texture tints the surface (2.0: its colours are the
    // surface's, vertex colour 0.5 grey). The terrain samples it at two
    // scales, the second at an odd ratio so their repeats never line up,
    // and far away the fine one, whose repeat would show as a regular
    // pattern across a mountainside, fades out.
    vec3 p = (v_world + u_detail_offset) * u_detail_per_m;
    vec3 fine = texture(u_detail, p).rgb, coarse = texture(u_detail, p * 0.137 + 0.31).rgb;
    float far = clamp(distance / 300.0, 0.0, 1.0);
    vec3 detail = mix(fine * 2.0, mix(fine * coarse * 1.6, coarse * 1.15, far), u_detail_terrain);
    // Terrain: rock where the slope sheds snow (past about 35 degrees) or
    // the vertex colour says so (the wind-stripped peaks), its edge broken
    // by the coarse texture; snow holds on the flats.
    float rock = clamp(max((0.9 - normal.y) * 6.0, (0.92 - v_color.g) * 3.0) + coarse.g - 0.55, 0.0, 1.0);
    rock = smoothstep(0.2, 0.6, rock) * u_detail_terrain;
    albedo *= mix(vec3(1.0), detail, u_detail_amount * (1.0 - u_detail_terrain * 0.7));
    albedo = mix(albedo, ROCK * detail, rock);
    albedo = mix(albedo, albedo * texture(u_surface, v_uv).rgb, u_surface_amount);
    albedo *= albedo;
    // Wind-packed drifts: two trains of ripples across the snow (a few
    // metres and about one), bent by each other and by the coarse texture
    // so they never look ruled, tilt the normal by their exact slope; the
    // drifts take the sun on one side and the blue sky on the other.
    // Faded out before a ripple gets too thin for its pixels.
    // Drifts and glints are near terrain only: far fragments skip them.
    bool near_snow = u_detail_terrain > 0.5 && distance < 45.0;
    if (near_snow) {
        vec2 q = v_world.xz;
        vec2 k1 = vec2(1.9, 0.7), k2 = vec2(-2.3, 4.1);
        float bend = 0.8 * sin(dot(q, k2 * 0.31)) + 11.0 * coarse.r;
        vec2 slope = cos(dot(q, k1) + bend) * (k1 + 0.8 * cos(dot(q, k2 * 0.31)) * k2 * 0.31) * 0.1
                   + cos(dot(q, k2) + bend) * k2 * 0.02;
        float drift = (1.0 - rock) * clamp(1.5 - distance / 30.0, 0.0, 1.0);
        normal = normalize(normal - vec3(slope.x, 0.0, slope.y) * drift);
    }

    float facing = dot(normal, u_sun_direction);
    float sun = max(facing, 0.0) * sun_visibility(v_shadow, 1.0 - abs(facing));
    float sky = 0.55 + 0.45 * normal.y;
    float bounce = 0.5 - 0.5 * normal.y;
    vec3 light = u_sun_color * sun + SKY * sky + u_sun_color * bounce * 0.12;
    vec3 color = albedo * light;
    // Glints: each 8 cm cell of sunlit snow has a tilted facet that flashes
    // when it mirrors the sun into the eye; faded out before the cells get
    // smaller than a few pixels, so they never shimmer.
    if (near_snow && distance < 24.0) {
        vec3 cell = floor(v_world * 12.0);
        vec3 facet = normalize(normal + (vec3(cell_hash(cell), cell_hash(cell + 7.1), cell_hash(cell + 3.3)) - 0.5) * 0.5);
        float mirror = max(dot(reflect(-view, facet), u_sun_direction), 0.0);
        float glint = step(0.6, cell_hash(cell + 11.0)) * pow(mirror, 90.0) * (1.0 - rock);
        color += u_sun_color * sun * glint * 6.0 * clamp(2.0 - distance / 12.0, 0.0, 1.0);
    }

    // Height fog: denser low down, thinning above the valley (1/e every
    // 80 m: the ray's mean density), and lit by the sun when looking
    // towards it.
    float rise = v_world.y - u_camera.y;
    float thinning = abs(rise) > 1.0 ? (exp(-u_camera.y / 80.0) - exp(-v_world.y / 80.0)) * 80.0 / rise
                                     : exp(-u_camera.y / 80.0);
    float fog = 1.0 - exp(-distance * u_fog_density * max(thinning, 0.05));
    // The glow is the air's, as bright as the horizon: none in black space.
    vec3 air = u_horizon * u_horizon * (1.0 + u_sun_color * 0.2 * pow(max(dot(-view, u_sun_direction), 0.0), 8.0));
    color = mix(color, air, fog) * u_grade;
    // A filmic curve (a toe and a soft shoulder); emissive surfaces keep
    // their own colour, only fogged.
    color = color * (2.51 * color + 0.03) / (color * (2.43 * color + 0.59) + 0.14);
    // The curve greys the brights; winter light keeps its colours.
    color = max(mix(vec3(dot(color, vec3(0.3, 0.59, 0.11))), color, 1.3), 0.0);
    color = mix(color, mix(albedo, air, fog), u_unlit);
    o_color = vec4(sqrt(clamp(color, 0.0, 1.0)), v_color.a * u_tint.a);
}
