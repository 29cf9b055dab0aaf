// A low winter sun: warm key light through the shadow map, the blue sky's
// light where the sun does not reach, a little warm bounce from the snow,
// glints on sunlit snow; height fog that takes the sun's colour towards
// it; a filmic tone curve and the beat's colour grade. Light is summed in
// linear terms (colours squared in, square root out); how far it is beyond
// the curve's white goes into alpha, for the bloom (post.fs.glsl).
// Compiled three ways (render.c): plain; LIT_TEXTURED, with the 3-D detail
// and the 2-D surface texture; LIT_TERRAIN, with the terrain's rock and
// snow. A software rasteriser runs both sides of every branch, so what a
// surface does not need is left out of its program, not skipped.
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
// 2-D texture through the vertex uv (the flag); white where there is none.
// Stored as a 3-D texture one layer deep, sampled at that layer's centre
// (the same texels), so one upload with its mipmaps made on the CPU
// (gfx_texture_3d) serves every texture of the film.
uniform sampler3D u_surface;
uniform sampler2DShadow u_shadow_map;
// The terrain's own shadow (render_terrain_shadow): the height under
// which the terrain hides a point from the sun, over the world's x, z.
uniform sampler2D u_terrain_shadow;
uniform vec2 u_terrain_shadow_scale;    // texture units per metre; metres added to heights, 1e4 = none
in vec3 v_world;
in vec3 v_normal;
in vec4 v_color;
in vec2 v_uv;
in vec3 v_shadow;
in float v_thinning;
out vec4 o_color;

const vec3 SKY = vec3(0.2, 0.32, 0.68) * 0.8;
const vec3 ROCK = vec3(0.3, 0.25, 0.21);

float sun_visibility(vec3 p, float slope)
{
    if (p.x <= 0.0 || p.y <= 0.0 || p.x >= 1.0 || p.y >= 1.0 || p.z >= 1.0)
        return 1.0;
    // Slope-scaled bias against acne. One tap: the comparison's linear
    // filter blends the four nearest texels, and with the terrain's shadow
    // baked only the objects' shadows come from here; four taps cost
    // llvmpipe 8 % of a frame and changed their edges by less than 41 dB.
    return texture(u_shadow_map, vec3(p.xy, p.z - 0.0006 - 0.0025 * slope));
}

// Dark a metre and a half under the shadow's height: as soft as a sun's
// penumbra a few hundred metres behind a ridge, and wide enough that the
// terrain's mesh (a sample in two) never shades its own sunlit slopes.
float terrain_visibility()
{
    float shadow_height = texture(u_terrain_shadow, v_world.xz * u_terrain_shadow_scale.x + 0.5).r;
    return clamp((v_world.y + u_terrain_shadow_scale.y - shadow_height) * 0.7 + 1.0, 0.0, 1.0);
}

void main()
{
    vec3 normal = normalize(gl_FrontFacing ? v_normal : -v_normal);
    vec3 to_eye = u_camera - v_world;
    float distance = length(to_eye);
    vec3 view = to_eye / distance;
    vec3 albedo = v_color.rgb * u_tint.rgb;
#ifdef LIT_TERRAIN
    // The texture at two scales, the second at an odd ratio so their
    // repeats never line up; far away the fine one, whose repeat would
    // show as a regular pattern across a mountainside, fades out. Rock
    // where the slope sheds snow (past about 35 degrees) or the vertex
    // colour says so (the wind-stripped peaks), its edge broken by the
    // coarse texture; snow holds on the flats.
    vec3 p = v_world * u_detail_per_m;
    vec3 fine = texture(u_detail, p).rgb, coarse = texture(u_detail, p * 0.137 + 0.31).rgb;
    vec3 detail = mix(fine * coarse * 1.6, coarse * 1.15, clamp(distance / 300.0, 0.0, 1.0));
    float rock = clamp(max((0.9 - normal.y) * 6.0, (0.92 - v_color.g) * 3.0) + coarse.g - 0.55, 0.0, 1.0);
    rock = smoothstep(0.2, 0.6, rock);
    albedo = mix(albedo * mix(vec3(1.0), detail, 0.3 * u_detail_amount), ROCK * detail, rock);
    // Wind-packed drifts: ripples about 3 m apart across the snow, bent by
    // both textures so they never look ruled, tilt the normal by their
    // slope: each takes the sun on one side and the blue sky on the other.
    // Faded out before a ripple gets too thin for its pixels.
    vec2 wind = vec2(1.9, 0.7);
    float drift = cos(dot(v_world.xz, wind) + 11.0 * coarse.r + 4.0 * fine.g) * (1.0 - rock)
                * clamp(1.5 - distance / 30.0, 0.0, 1.0);
    normal = normalize(normal - vec3(wind.x, 0.0, wind.y) * drift * 0.12);
#endif
#ifdef LIT_TEXTURED
    // The detail texture tints the surface (2.0: its colours are the
    // surface's, vertex colour 0.5 grey).
    albedo *= mix(vec3(1.0), texture(u_detail, (v_world + u_detail_offset) * u_detail_per_m).rgb * 2.0,
                  u_detail_amount) * texture(u_surface, vec3(v_uv, 0.5)).rgb;
#endif
    albedo *= albedo;

    float facing = dot(normal, u_sun_direction);
    float sun = max(facing, 0.0) * sun_visibility(v_shadow, 1.0 - abs(facing)) * terrain_visibility();
    // Sky light from above, the sun's bounce off the snow from below.
    vec3 color = albedo * (u_sun_color * (sun + 0.06 - 0.06 * normal.y) + SKY * (0.55 + 0.45 * normal.y));
    vec3 glint = vec3(0.0);
#ifdef LIT_TERRAIN
    // Glints: each 8 cm cell of sunlit snow has a tilted facet that flashes
    // when it mirrors the sun into the eye. The cell's random tilt is a
    // hash of fract and dot only (a sine hash differs between GPUs). Faded
    // out before the cells get smaller than a few pixels, so they never
    // shimmer.
    vec3 cell = fract(floor(v_world * 12.0) * vec3(0.1031, 0.1030, 0.0973));
    cell += dot(cell, cell.yzx + 33.33);
    vec3 tilt = fract((cell.xxy + cell.yzz) * cell.zyx) - 0.5;
    float mirror = max(dot(normalize(normal + tilt * 0.5), normalize(view + u_sun_direction)), 0.0);
    mirror *= mirror;
    mirror *= mirror;
    mirror *= mirror;
    mirror *= mirror;
    mirror *= mirror;
    mirror *= mirror;
    glint = u_sun_color * sun * mirror * mirror * step(0.6, tilt.z + 0.5) * (1.0 - rock) * 4.0
          * clamp(2.0 - distance / 12.0, 0.0, 1.0);
    color += glint;
#endif

    // Height fog, lit by the sun when looking towards it; the glow is the
    // air's, as bright as the horizon: none in black space.
    float fog = 1.0 - exp(-distance * u_fog_density * v_thinning);
    float toward = max(-dot(view, u_sun_direction), 0.0);
    toward *= toward;
    toward *= toward;
    vec3 air = u_horizon * u_horizon * (1.0 + u_sun_color * 0.2 * toward * toward);
    color = mix(color, air, fog) * u_grade;
    // Light beyond the curve's white, for the bloom: the glints count
    // thrice (they are too small to bloom by their light alone), emissive
    // surfaces none.
    float opacity = v_color.a * u_tint.a;
    float beyond = dot(max(color + glint * 2.0 - 3.0, 0.0), vec3(0.1)) * (1.0 - u_unlit);
    // A filmic curve (a toe and a soft shoulder); emissive surfaces keep
    // their own colour, only fogged.
    color = color * (2.51 * color + 0.03) / (color * (2.43 * color + 0.59) + 0.14);
    // The curve greys the brights; winter light keeps its colours.
    color = max(mix(vec3(dot(color, vec3(0.3, 0.59, 0.11))), color, 1.45), 0.0);
    color = mix(color, mix(albedo, air, fog), u_unlit);
    // A see-through surface blends by its opacity and leaves the alpha
    // behind it as it is (render.c); an opaque one stores an eighth of the
    // light beyond white there.
    o_color = vec4(sqrt(clamp(color, 0.0, 1.0)), opacity < 0.9 ? opacity : beyond * 0.125);
}
