#include "ConvexCollision.hpp"

#include <cmath>
#include <limits>

namespace vedo::poly {

namespace {

// B's vertices and planes in A's frame; per thread, so that the detectors
// allocate nothing per pair once warmed up.
struct Placed {
  std::vector<Vec3> v, n;
  std::vector<Scalar> d;
};
thread_local Placed tlsB;
thread_local std::vector<Vec3> tlsPoly[2];

struct Query {
  Scalar sep = -std::numeric_limits<Scalar>::infinity();
  int face = -1, edgeA = -1, edgeB = -1;
  Vec3 axis = Vec3::UnitZ();
};

Query faceQuery(const std::vector<Vec3>& n, const std::vector<Scalar>& d,
                const std::vector<Vec3>& v) {
  Query q;
  for (std::size_t f = 0; f < n.size(); ++f) {
    Scalar s = std::numeric_limits<Scalar>::infinity();
    for (const Vec3& p : v) s = std::min(s, n[f].dot(p));
    s -= d[f];
    if (s > q.sep) q.sep = s, q.face = int(f), q.axis = n[f];
  }
  return q;
}

// Whether arcs a-b and c-d on the Gauss map cross: then edges with those
// adjacent normals form a face of the Minkowski difference.
bool minkowskiFace(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 bxa = b.cross(a), dxc = d.cross(c);
  const Scalar cba = c.dot(bxa), dba = d.dot(bxa), adc = a.dot(dxc), bdc = b.dot(dxc);
  return cba * dba < 0 && adc * bdc < 0 && cba * bdc > 0;
}

Query edgeQuery(const ConvexMesh& A, const Placed& B, const ConvexMesh& Bm) {
  Query q;
  for (std::size_t i = 0; i < A.edges.size(); ++i) {
    const auto& ea = A.edges[i];
    const Vec3& a = A.normals[std::size_t(ea[2])];
    const Vec3& b = A.normals[std::size_t(ea[3])];
    const Vec3& pa = A.vertices[std::size_t(ea[0])];
    const Vec3 ua = A.vertices[std::size_t(ea[1])] - pa;
    for (std::size_t j = 0; j < Bm.edges.size(); ++j) {
      const auto& eb = Bm.edges[j];
      if (!minkowskiFace(a, b, -B.n[std::size_t(eb[2])], -B.n[std::size_t(eb[3])])) continue;
      const Vec3& pb = B.v[std::size_t(eb[0])];
      const Vec3 ub = B.v[std::size_t(eb[1])] - pb;
      Vec3 axis = ua.cross(ub);
      const Scalar len = axis.norm();
      if (len < 1e-6 * ua.norm() * ub.norm()) continue; // parallel: a face axis covers it
      axis /= len;
      if (axis.dot(pa) < 0) axis = -axis; // A's centre (the origin) is behind its edge
      const Scalar s = axis.dot(pb - pa);
      if (s > q.sep) q.sep = s, q.edgeA = int(i), q.edgeB = int(j), q.axis = axis;
    }
  }
  return q;
}

void place(const ConvexMesh& B, const Mat3& R, const Vec3& t, Placed& out) {
  out.v.resize(B.vertices.size());
  out.n.resize(B.normals.size());
  out.d.resize(B.offsets.size());
  for (std::size_t k = 0; k < B.vertices.size(); ++k) out.v[k] = R * B.vertices[k] + t;
  for (std::size_t k = 0; k < B.normals.size(); ++k) {
    out.n[k] = R * B.normals[k];
    out.d[k] = B.offsets[k] + out.n[k].dot(t);
  }
}

// Sutherland-Hodgman against one plane s . x <= o.
void clip(const std::vector<Vec3>& in, const Vec3& s, Scalar o, std::vector<Vec3>& out) {
  out.clear();
  const std::size_t n = in.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& p = in[k];
    const Vec3& q = in[(k + 1) % n];
    const Scalar dp = s.dot(p) - o, dq = s.dot(q) - o;
    if (dp <= 0) out.push_back(p);
    if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0)) out.push_back(p + (q - p) * (dp / (dp - dq)));
  }
}

// Reference face (vertices rv, loop, normal rn, offset rd) against the
// incident polygon of the other body; points below the reference plane.
void faceContact(const std::vector<Vec3>& rv, const std::vector<int>& loop, const Vec3& rn,
                 Scalar rd, const std::vector<Vec3>& iv, const std::vector<int>& inc, Scalar maxGap,
                 Manifold& out) {
  std::vector<Vec3>& a = tlsPoly[0];
  std::vector<Vec3>& b = tlsPoly[1];
  a.clear();
  for (int k : inc) a.push_back(iv[std::size_t(k)]);
  for (std::size_t k = 0; k < loop.size() && !a.empty(); ++k) {
    const Vec3& p = rv[std::size_t(loop[k])];
    const Vec3& q = rv[std::size_t(loop[(k + 1) % loop.size()])];
    const Vec3 s = (q - p).cross(rn);
    const Scalar len = s.norm();
    if (!(len > 0)) continue;
    clip(a, s / len, s.dot(p) / len, b);
    std::swap(a, b);
  }
  for (const Vec3& p : a) {
    const Scalar dist = rn.dot(p) - rd;
    if (dist < maxGap) out.add(p - 0.5 * dist * rn, -dist);
  }
}

int incidentFace(const std::vector<Vec3>& normals, const Vec3& n) {
  int best = 0;
  for (std::size_t f = 1; f < normals.size(); ++f)
    if (normals[f].dot(n) < normals[std::size_t(best)].dot(n)) best = int(f);
  return best;
}

// Closest points of segments p1 + s d1 and p2 + t d2.
void closestOnSegments(const Vec3& p1, const Vec3& d1, const Vec3& p2, const Vec3& d2, Vec3& c1,
                       Vec3& c2) {
  const Vec3 r = p1 - p2;
  const Scalar a = d1.dot(d1), e = d2.dot(d2), f = d2.dot(r), c = d1.dot(r), b = d1.dot(d2);
  const Scalar den = a * e - b * b;
  Scalar s = den > 0 ? std::clamp((b * f - c * e) / den, Scalar(0), Scalar(1)) : 0;
  Scalar t = (b * s + f) / e;
  if (t < 0)
    t = 0, s = std::clamp(-c / a, Scalar(0), Scalar(1));
  else if (t > 1)
    t = 1, s = std::clamp((b - c) / a, Scalar(0), Scalar(1));
  c1 = p1 + d1 * s;
  c2 = p2 + d2 * t;
}

} // namespace

Separation separation(const ConvexMesh& A, const ConvexMesh& B, const Mat3& R, const Vec3& t) {
  Placed& P = tlsB;
  place(B, R, t, P);
  const Query qa = faceQuery(A.normals, A.offsets, P.v);
  const Query qb = faceQuery(P.n, P.d, A.vertices);
  const Query qe = edgeQuery(A, P, B);
  Separation s{qa.sep, qa.axis};
  if (qb.sep > s.distance) s = {qb.sep, -qb.axis};
  if (qe.sep > s.distance) s = {qe.sep, qe.axis};
  return s;
}

bool collide(const ConvexMesh& A, const ConvexMesh& B, const Mat3& R, const Vec3& t, Scalar maxGap,
             Manifold& out) {
  out.clear();
  Placed& P = tlsB;
  place(B, R, t, P);
  const Query qa = faceQuery(A.normals, A.offsets, P.v);
  if (qa.sep > maxGap) return false;
  const Query qb = faceQuery(P.n, P.d, A.vertices);
  if (qb.sep > maxGap) return false;
  const Query qe = edgeQuery(A, P, B);
  if (qe.sep > maxGap) return false;
  // Faces are preferred within a small tolerance: they give a manifold, and
  // the choice must not flicker between steps for resting bodies.
  const Scalar tol = 1e-4 * std::min(A.radius, B.radius);
  const Scalar faceSep = std::max(qa.sep, qb.sep);
  if (qe.edgeA >= 0 && qe.sep > faceSep + tol) {
    const auto& ea = A.edges[std::size_t(qe.edgeA)];
    const auto& eb = B.edges[std::size_t(qe.edgeB)];
    const Vec3& pa = A.vertices[std::size_t(ea[0])];
    const Vec3& pb = P.v[std::size_t(eb[0])];
    Vec3 ca, cb;
    closestOnSegments(pa, A.vertices[std::size_t(ea[1])] - pa, pb, P.v[std::size_t(eb[1])] - pb, ca,
                      cb);
    out.normal = -qe.axis;
    out.add(0.5 * (ca + cb), -qe.sep);
    return true;
  }
  if (qb.sep > qa.sep + tol) {
    const std::size_t f = std::size_t(qb.face);
    out.normal = P.n[f];
    faceContact(P.v, B.faces[f], P.n[f], P.d[f], A.vertices,
                A.faces[std::size_t(incidentFace(A.normals, P.n[f]))], maxGap, out);
  } else {
    const std::size_t f = std::size_t(qa.face);
    out.normal = -A.normals[f];
    faceContact(A.vertices, A.faces[f], A.normals[f], A.offsets[f], P.v,
                B.faces[std::size_t(incidentFace(P.n, A.normals[f]))], maxGap, out);
  }
  if (out.count == 0) {
    // Clipping lost every point to round-off on a grazing contact: fall
    // back to the deepest vertex along the normal.
    const Scalar sep = std::max(qa.sep, qb.sep);
    const bool refA = !(qb.sep > qa.sep + tol);
    const std::vector<Vec3>& verts = refA ? P.v : A.vertices;
    const Vec3 dir = refA ? Vec3(out.normal) : Vec3(-out.normal); // into the reference body
    std::size_t best = 0;
    for (std::size_t k = 1; k < verts.size(); ++k)
      if (verts[k].dot(dir) > verts[best].dot(dir)) best = k;
    out.add(verts[best] + 0.5 * sep * (refA ? Vec3(out.normal) : Vec3(-out.normal)), -sep);
  }
  out.reduce();
  return true;
}

} // namespace vedo::poly
