#version 330 core
// The per-pixel path of advgl/dewarp_gl.h: advgl/dewarp.h's inverse mapping evaluated per
// fragment (the same formulas in float), then one lookup of the source image there.
// PRODUCE (a define, 0 or 1) picks the direction: a variant each, so undoing a lens runs no
// Newton loop (llvmpipe executes uniform branches' both sides).
uniform sampler2D image;
uniform int model;       // 0 pinhole (OpenCV), 1 fisheye (OpenCV), 2 ideal equisolid
uniform vec4 lens_k;     // fx, fy, cx, cy of the lens
uniform vec3 radial;     // k1, k2, k3
uniform vec3 rational;   // k4, k5, k6
uniform vec2 tangential; // p1, p2
uniform vec4 view_k;     // fx, fy, cx, cy of the perspective view
uniform mat3 rotation;   // view ray -> lens ray
uniform vec2 dst_size, src_size;
uniform bool bottom_up; // the source's rows run bottom-up (t = 1 - ...)
in vec2 uv; // 0..1 over the viewport (fullscreen.vert)
out vec4 color;

const float PI = 3.14159265358979;

// Normalised pinhole distortion and its Jacobian (columns d/dx, d/dy).
vec2 distort(vec2 p, out mat2 J)
{
    float r2 = dot(p, p);
    float n = 1.0 + r2 * (radial.x + r2 * (radial.y + r2 * radial.z));
    float d = 1.0 + r2 * (rational.x + r2 * (rational.y + r2 * rational.z));
    float g = n / d;
    float dn = radial.x + r2 * (2.0 * radial.y + 3.0 * r2 * radial.z);
    float dd = rational.x + r2 * (2.0 * rational.y + 3.0 * r2 * rational.z);
    float dg = (dn * d - n * dd) / (d * d);
    float p1 = tangential.x, p2 = tangential.y;
    float cross = 2.0 * p.x * p.y * dg + 2.0 * p1 * p.x + 2.0 * p2 * p.y;
    J = mat2(g + 2.0 * p.x * p.x * dg + 2.0 * p1 * p.y + 6.0 * p2 * p.x, cross,
             cross, g + 2.0 * p.y * p.y * dg + 6.0 * p1 * p.y + 2.0 * p2 * p.x);
    return vec2(p.x * g + 2.0 * p1 * p.x * p.y + p2 * (r2 + 2.0 * p.x * p.x),
                p.y * g + p1 * (r2 + 2.0 * p.y * p.y) + 2.0 * p2 * p.x * p.y);
}

float theta_d(float t, out float slope)
{
    if (model == 2) {
        slope = cos(0.5 * t);
        return 2.0 * sin(0.5 * t);
    }
    float t2 = t * t;
    slope = 1.0 + t2 * (3.0 * radial.x + t2 * (5.0 * radial.y + t2 * (7.0 * radial.z +
                                                                    t2 * 9.0 * rational.x)));
    return t * (1.0 + t2 * (radial.x + t2 * (radial.y + t2 * (radial.z + t2 * rational.x))));
}

#if !PRODUCE
bool project(vec3 dir, out vec2 px)
{
    vec2 xd;
    px = vec2(0.0);
    if (model == 0) {
        if (dir.z <= 0.0)
            return false;
        mat2 J;
        xd = distort(dir.xy / dir.z, J);
        if (determinant(J) <= 0.0)
            return false;
    } else {
        float rxy = length(dir.xy);
        float t = atan(rxy, dir.z), slope;
        float td = theta_d(t, slope);
        if (slope <= 0.0)
            return false;
        xd = rxy > 0.0 ? dir.xy * (td / rxy) : vec2(0.0);
    }
    px = lens_k.xy * xd + lens_k.zw;
    return true;
}

#endif

#if PRODUCE
bool unproject(vec2 px, out vec3 dir)
{
    vec2 xd = (px - lens_k.zw) / lens_k.xy;
    dir = vec3(0.0, 0.0, 1.0);
    if (model == 0) {
        vec2 x = xd;
        for (int i = 0; i < 20; i++) {
            mat2 J;
            vec2 e = distort(x, J) - xd;
            if (determinant(J) <= 0.0)
                return false;
            x -= inverse(J) * e;
        }
        mat2 J;
        if (length(distort(x, J) - xd) > 1e-4)
            return false;
        dir = normalize(vec3(x, 1.0));
        return true;
    }
    float td = length(xd), t;
    if (model == 2) {
        if (td > 2.0)
            return false;
        t = 2.0 * asin(0.5 * td);
    } else {
        t = td;
        for (int i = 0; i < 20; i++) {
            float slope;
            float e = theta_d(t, slope) - td;
            if (slope <= 0.0)
                return false;
            t -= e / slope;
        }
        float slope;
        /* converged, as the CPU inverse insists (a lens whose curve turns back can leave
         * Newton wandering: no pixel then, not a wrong one) */
        if (t < 0.0 || t >= PI || abs(theta_d(t, slope) - td) > 1e-4)
            return false;
    }
    dir = td > 0.0 ? vec3(xd * (sin(t) / td), cos(t)) : vec3(0.0, 0.0, 1.0);
    return true;
}
#endif

void main()
{
    vec2 dst = vec2(uv.x * dst_size.x - 0.5, (1.0 - uv.y) * dst_size.y - 0.5);
    vec2 src = vec2(0.0);
    bool ok;
#if PRODUCE
    vec3 d;
    ok = unproject(dst, d);
    vec3 q = transpose(rotation) * d;
    ok = ok && q.z > 1e-6;
    if (ok)
        src = view_k.xy * q.xy / q.z + view_k.zw;
#else
    ok = project(rotation * vec3((dst - view_k.zw) / view_k.xy, 1.0), src);
#endif
    vec2 st = (src + 0.5) / src_size;
    if (!ok || any(lessThan(st, vec2(0.0))) || any(greaterThan(st, vec2(1.0))))
        discard;
    color = texture(image, bottom_up ? vec2(st.x, 1.0 - st.y) : st);
}
