// Conservative light depth for the traversal's early depth test. A fragment survives the
// culling prepass when its depth is below the texel's farthest sample depth, so its depth must
// never exceed the triangle's nearest depth inside that texel. The triangle's depth plane
// (affine in texel coordinates for orthographic and perspective lights alike), lowered by its
// largest change over half a texel in x and y, is at each texel centre at most the plane's
// minimum over the whole texel: far tighter than one nearest depth for the whole triangle on
// long or steep triangles. Where the plane is ill-conditioned (nearly edge-on projections) the
// triangle's nearest depth is used instead.

struct DepthPlane {
    vec3 coefficients;  // depth = dot(coefficients, vec3(texel, 1)) - margin
    float margin;
    float nearest;  // fallback: the triangle's nearest depth
    bool usePlane;
};

DepthPlane makeDepthPlane(vec2 t[3], float z[3]) {
    DepthPlane p;
    p.nearest = min(min(z[0], z[1]), z[2]);
    vec2 e1 = t[1] - t[0], e2 = t[2] - t[0];
    float det = e1.x * e2.y - e1.y * e2.x;
    float dz1 = z[1] - z[0], dz2 = z[2] - z[0];
    // Cramer's rule for the gradient (a, b) of z over texel space.
    float a = (dz1 * e2.y - dz2 * e1.y) / det;
    float b = (dz2 * e1.x - dz1 * e2.x) / det;
    p.coefficients = vec3(a, b, z[0] - a * t[0].x - b * t[0].y);
    p.margin = (0.5 + pc.misc.z) * (abs(a) + abs(b));  // over the dilated texel
    // A plane that drops below the nearest depth within a texel gains nothing, and guards the
    // division: slivers give huge gradients.
    p.usePlane = abs(det) > 1e-6 && p.margin < (max(max(z[0], z[1]), z[2]) - p.nearest) &&
                 !any(isnan(p.coefficients)) && !any(isinf(p.coefficients));
    return p;
}

float depthAt(DepthPlane p, vec2 texel) {
    return p.usePlane ? dot(p.coefficients, vec3(texel, 1.0)) - p.margin : p.nearest;
}
