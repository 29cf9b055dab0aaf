// A screen-space rectangle given in normalised device coordinates.
uniform vec4 u_rect;
out vec2 v_uv;

void main()
{
    vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1));
    v_uv = corner;
    gl_Position = vec4(u_rect.xy + corner * u_rect.zw, 0.0, 1.0);
}
