#include "ConvexCollision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vedo::poly {

namespace {

constexpr Scalar kInf = std::numeric_limits<Scalar>::infinity();

struct Query {
  Scalar sep = -kInf;
  int face = -1, edgeA = -1, edgeB = -1;
  Vec3 axis = Vec3::UnitZ();
};

// Largest separation of the vertices of `other` from the face planes of
// `ref`; stops at the first face beyond maxGap (a separating axis).
Query faceQuery(const MeshView& ref, const MeshView& other, Scalar maxGap) {
  Query q;
  const std::size_t nf = ref.faceCount(), nv = other.vertexCount();
  for (std::size_t f = 0; f < nf; ++f) {
    const Vec3 n = ref.n[f];
    Scalar s = kInf;
    for (std::size_t k = 0; k < nv; ++k) s = std::min(s, n.dot(other.v[k]));
    s -= ref.d[f];
    if (s > q.sep) {
      q.sep = s, q.face = int(f), q.axis = n;
      if (s > maxGap) return q;
    }
  }
  return q;
}

// Edge pairs whose arcs cross on the Gauss map (A's normals a, b against B's
// negated normals c, d) form faces of the Minkowski difference; only those
// give candidate axes. With arc_A = b x a and arc_B = d x c (the sign of the
// negation cancels), the test of Gregorius (2013)
//   (c . bxa)(d . bxa) < 0, (a . dxc)(b . dxc) < 0, (c . bxa)(b . dxc) > 0
// needs, per edge of A, the dots of B's face normals with arc_A once
// (faceDots), then per edge of B two look-ups before any other work.
Query edgeQuery(const MeshView& A, const MeshView& B, Scalar maxGap, CollideScratch& s) {
  Query q;
  const ConvexMesh& TA = *A.topology;
  const ConvexMesh& TB = *B.topology;
  const std::size_t nfB = B.faceCount(), neA = A.edgeCount(), neB = B.edgeCount();
  s.faceDots.resize(nfB);
  Scalar* dots = s.faceDots.data();
  for (std::size_t i = 0; i < neA; ++i) {
    const auto& ea = TA.edges[i];
    const Vec3 arcA = A.arc[i];
    for (std::size_t f = 0; f < nfB; ++f) dots[f] = B.n[f].dot(arcA); // = -(c . bxa)
    const Vec3& a = A.n[std::size_t(ea[2])];
    const Vec3& b = A.n[std::size_t(ea[3])];
    const Vec3& pa = A.v[std::size_t(ea[0])];
    const Vec3 ua = A.v[std::size_t(ea[1])] - pa;
    for (std::size_t j = 0; j < neB; ++j) {
      const auto& eb = TB.edges[j];
      const Scalar s2 = dots[eb[2]], s3 = dots[eb[3]];
      if (!(s2 * s3 < 0)) continue;
      const Vec3& arcB = B.arc[j];
      const Scalar adc = a.dot(arcB), bdc = b.dot(arcB);
      if (!(adc * bdc < 0 && s2 * bdc < 0)) continue;
      const Vec3& pb = B.v[std::size_t(eb[0])];
      const Vec3 ub = B.v[std::size_t(eb[1])] - pb;
      Vec3 axis = ua.cross(ub);
      const Scalar len = axis.norm();
      if (len < 1e-6 * ua.norm() * ub.norm()) continue; // parallel: a face axis covers it
      axis /= len;
      if (axis.dot(pa - A.centre) < 0) axis = -axis; // A's centre is behind its edge
      const Scalar sep = axis.dot(pb - pa);
      if (sep > q.sep) {
        q.sep = sep, q.edgeA = int(i), q.edgeB = int(j), q.axis = axis;
        if (sep > maxGap) return q;
      }
    }
  }
  return q;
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

// Reference face f of R against the incident face g of I; the clipped points
// below the reference plane, each with its own depth, midway through it.
void faceContact(const MeshView& R, std::size_t f, const MeshView& I, std::size_t g, Scalar maxGap,
                 Manifold& out, CollideScratch& s) {
  std::vector<Vec3>& a = s.poly[0];
  std::vector<Vec3>& b = s.poly[1];
  const std::vector<int>& loop = R.topology->faces[f];
  const Vec3 rn = R.n[f];
  const Scalar rd = R.d[f];
  a.clear();
  for (int k : I.topology->faces[g]) a.push_back(I.v[std::size_t(k)]);
  for (std::size_t k = 0; k < loop.size() && !a.empty(); ++k) {
    const Vec3& p = R.v[std::size_t(loop[k])];
    const Vec3& q = R.v[std::size_t(loop[(k + 1) % loop.size()])];
    const Vec3 side = (q - p).cross(rn);
    const Scalar len = side.norm();
    if (!(len > 0)) continue;
    clip(a, side / len, side.dot(p) / len, b);
    std::swap(a, b);
  }
  for (const Vec3& p : a) {
    const Scalar dist = rn.dot(p) - rd;
    if (dist < maxGap) out.add(p - 0.5 * dist * rn, -dist);
  }
}

// The face of m most anti-parallel to n.
std::size_t incidentFace(const MeshView& m, const Vec3& n) {
  std::size_t best = 0;
  Scalar bestDot = m.n[0].dot(n);
  for (std::size_t f = 1; f < m.faceCount(); ++f)
    if (const Scalar d = m.n[f].dot(n); d < bestDot) bestDot = d, best = f;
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

CollideScratch& localScratch() {
  thread_local CollideScratch s;
  return s;
}

} // namespace

MeshView viewOf(const ConvexMesh& m) {
  MeshView v;
  v.topology = &m;
  v.v = m.vertices.data();
  v.n = m.normals.data();
  v.d = m.offsets.data();
  v.arc = m.arcs.data();
  v.centre = Vec3::Zero();
  v.radius = m.radius;
  return v;
}

void PlacedMesh::placeVertices(const ConvexMesh& m, const Mat3& R, const Vec3& t) {
  v.resize(m.vertices.size());
  lo = Vec3::Constant(kInf);
  hi = -lo;
  for (std::size_t k = 0; k < m.vertices.size(); ++k) {
    v[k] = R * m.vertices[k] + t;
    lo = lo.cwiseMin(v[k]);
    hi = hi.cwiseMax(v[k]);
  }
  R_ = R;
  view.topology = &m;
  view.v = v.data();
  view.centre = t;
  view.radius = m.radius;
}

void PlacedMesh::placeRest() {
  const ConvexMesh& m = *view.topology;
  const Vec3 t = view.centre;
  n.resize(m.normals.size());
  d.resize(m.offsets.size());
  arc.resize(m.arcs.size());
  for (std::size_t k = 0; k < m.normals.size(); ++k) {
    n[k] = R_ * m.normals[k];
    d[k] = m.offsets[k] + n[k].dot(t);
  }
  for (std::size_t k = 0; k < m.arcs.size(); ++k) arc[k] = R_ * m.arcs[k];
  view.n = n.data();
  view.d = d.data();
  view.arc = arc.data();
}

PlacedBox::PlacedBox() : topo_(boxMesh(Vec3(1, 1, 1))) {
  view_.topology = &topo_;
  view_.v = v_;
  view_.n = topo_.normals.data();
  view_.d = d_;
  view_.arc = topo_.arcs.data();
  set(Vec3::Zero(), Vec3(1, 1, 1));
}

void PlacedBox::set(const Vec3& c, const Vec3& h) {
  for (int k = 0; k < 8; ++k)
    v_[k] = c + Vec3(k & 1 ? h.x() : -h.x(), k & 2 ? h.y() : -h.y(), k & 4 ? h.z() : -h.z());
  for (int a = 0; a < 3; ++a) {
    d_[2 * a] = -c[a] + h[a];    // normal -e_a
    d_[2 * a + 1] = c[a] + h[a]; // normal +e_a
  }
  view_.centre = c;
  view_.radius = h.norm();
}

bool collide(const MeshView& A, const MeshView& B, Scalar maxGap, Manifold& out,
             CollideScratch& s) {
  out.clear();
  const Query qa = faceQuery(A, B, maxGap);
  if (qa.sep > maxGap) return false;
  const Query qb = faceQuery(B, A, maxGap);
  if (qb.sep > maxGap) return false;
  const Query qe = edgeQuery(A, B, maxGap, s);
  if (qe.sep > maxGap) return false;
  // Faces are preferred within a small tolerance: they give a manifold, and
  // the choice must not flicker between steps for resting bodies.
  const Scalar tol = 1e-4 * std::min(A.radius, B.radius);
  const Scalar faceSep = std::max(qa.sep, qb.sep);
  if (qe.edgeA >= 0 && qe.sep > faceSep + tol) {
    const auto& ea = A.topology->edges[std::size_t(qe.edgeA)];
    const auto& eb = B.topology->edges[std::size_t(qe.edgeB)];
    const Vec3& pa = A.v[std::size_t(ea[0])];
    const Vec3& pb = B.v[std::size_t(eb[0])];
    Vec3 ca, cb;
    closestOnSegments(pa, A.v[std::size_t(ea[1])] - pa, pb, B.v[std::size_t(eb[1])] - pb, ca, cb);
    out.normal = -qe.axis;
    out.add(0.5 * (ca + cb), -qe.sep);
    return true;
  }
  const bool refA = !(qb.sep > qa.sep + tol);
  if (refA) {
    const std::size_t f = std::size_t(qa.face);
    out.normal = -A.n[f];
    faceContact(A, f, B, incidentFace(B, A.n[f]), maxGap, out, s);
  } else {
    const std::size_t f = std::size_t(qb.face);
    out.normal = B.n[f];
    faceContact(B, f, A, incidentFace(A, B.n[f]), maxGap, out, s);
  }
  if (out.count == 0) {
    // Clipping lost every point to round-off on a grazing contact: fall
    // back to the deepest vertex along the normal.
    const Scalar sep = faceSep;
    const MeshView& other = refA ? B : A;
    const Vec3 dir = refA ? Vec3(out.normal) : Vec3(-out.normal); // into the reference body
    std::size_t best = 0;
    for (std::size_t k = 1; k < other.vertexCount(); ++k)
      if (other.v[k].dot(dir) > other.v[best].dot(dir)) best = k;
    out.add(other.v[best] + 0.5 * sep * (refA ? Vec3(out.normal) : Vec3(-out.normal)), -sep);
  }
  out.reduce();
  return true;
}

bool collide(const ConvexMesh& A, const ConvexMesh& B, const Mat3& R, const Vec3& t, Scalar maxGap,
             Manifold& out) {
  thread_local PlacedMesh placed;
  placed.place(B, R, t);
  return collide(viewOf(A), placed.view, maxGap, out, localScratch());
}

Separation separation(const ConvexMesh& A, const ConvexMesh& B, const Mat3& R, const Vec3& t) {
  PlacedMesh P;
  P.place(B, R, t);
  const MeshView va = viewOf(A);
  const Query qa = faceQuery(va, P.view, kInf);
  const Query qb = faceQuery(P.view, va, kInf);
  const Query qe = edgeQuery(va, P.view, kInf, localScratch());
  Separation s{qa.sep, qa.axis};
  if (qb.sep > s.distance) s = {qb.sep, -qb.axis};
  if (qe.sep > s.distance) s = {qe.sep, qe.axis};
  return s;
}

} // namespace vedo::poly
